"""A single-node SLURM cluster on localhost for the profile test.

Installs Debian's ``slurm-wlm`` and ``munge`` (root, apt-get) and Snakemake's SLURM
executor plugin (pip) where missing, then starts ``munged``, ``slurmctld`` and
``slurmd`` with every file (key, socket, state, logs, pid files) in one scratch folder,
listening on the loopback interface only. :meth:`Cluster.stop` ends exactly the
daemons it started, by the pids their pid files gave at start.

The executor plugin clears every ``SLURM_*`` variable inside a job (so ``SLURM_CONF``
does not reach the job's ``srun``): while the cluster runs, the Debian default
location ``/etc/slurm/slurm.conf`` is a link to its configuration. An existing file
there is never touched (the cluster then refuses to start, saying so).
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

PACKAGES = {"slurmctld": "slurm-wlm", "slurmd": "slurm-wlm", "sbatch": "slurm-wlm",
            "munged": "munge"}
PLUGIN = "snakemake-executor-plugin-slurm"
SYSTEM_CONF = Path("/etc/slurm/slurm.conf")


class Unavailable(RuntimeError):
    """SLURM cannot be set up here; the message says why."""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def install() -> None:
    """Install what is missing, or raise :class:`Unavailable` with the reason."""
    missing = sorted({pkg for exe, pkg in PACKAGES.items()
                      if not shutil.which(exe) and not Path(f"/usr/sbin/{exe}").exists()})
    if missing:
        if os.geteuid() != 0 or not shutil.which("apt-get"):
            raise Unavailable(f"Debian packages {missing} missing and not installable "
                              "(needs root and apt-get)")
        env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        for cmd in (["apt-get", "update", "-qq"], ["apt-get", "install", "-y", "-qq", *missing]):
            r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=1200)
            if r.returncode:
                raise Unavailable(f"{' '.join(cmd)} failed: {r.stderr[-500:]}")
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        r = subprocess.run([sys.executable, "-m", "pip", "install", "-q", PLUGIN],
                           capture_output=True, text=True, timeout=600)
        if r.returncode:
            raise Unavailable(f"pip install {PLUGIN} failed: {r.stderr[-500:]}")


def _exe(name: str) -> str:
    return shutil.which(name) or f"/usr/sbin/{name}"


class Cluster:
    """munged + slurmctld + slurmd in ``root``; ``env`` points clients at it."""

    def __init__(self, root: Path, cpus: int = 2, memory_mb: int = 8000) -> None:
        self.root = root
        self.node = "localhost"
        self.cpus, self.memory_mb = cpus, memory_mb
        self.pids: list[int] = []
        self.conf = root / "slurm.conf"
        self.env = dict(os.environ, SLURM_CONF=str(self.conf))
        self.linked = False

    def _write(self) -> None:
        r = self.root
        for d in ("state", "spool", "log"):
            (r / d).mkdir(parents=True, exist_ok=True)
        key = r / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o400)
        ctl, node = _free_port(), _free_port()
        self.conf.write_text(f"""\
ClusterName=granular-test
SlurmctldHost={self.node}(127.0.0.1)
SlurmctldPort={ctl}
SlurmdPort={node}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={r}/munge.sock
StateSaveLocation={r}/state
SlurmdSpoolDir={r}/spool
SlurmctldPidFile={r}/slurmctld.pid
SlurmdPidFile={r}/slurmd.pid
SlurmctldLogFile={r}/log/slurmctld.log
SlurmdLogFile={r}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MinJobAge=900
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName={self.node} NodeAddr=127.0.0.1 CPUs={self.cpus} RealMemory={self.memory_mb} State=UNKNOWN
PartitionName=main Nodes={self.node} Default=YES MaxTime=INFINITE State=UP
""")

    def _start(self, cmd: list[str], pidfile: Path, what: str) -> None:
        r = subprocess.run(cmd, capture_output=True, text=True, env=self.env, timeout=60)
        if r.returncode:
            raise Unavailable(f"{what} did not start: {r.stderr[-800:] or r.stdout[-800:]}")
        for _ in range(100):
            if pidfile.is_file() and pidfile.read_text().strip():
                self.pids.append(int(pidfile.read_text().split()[0]))
                return
            time.sleep(0.1)
        raise Unavailable(f"{what} wrote no pid file {pidfile}")

    def start(self, timeout: float = 60) -> Cluster:
        self._write()
        if SYSTEM_CONF.exists() or SYSTEM_CONF.is_symlink():
            raise Unavailable(f"{SYSTEM_CONF} exists (a configured SLURM): not touching it")
        SYSTEM_CONF.parent.mkdir(parents=True, exist_ok=True)
        SYSTEM_CONF.symlink_to(self.conf)
        self.linked = True
        r = self.root
        self._start([_exe("munged"), "--force", f"--key-file={r}/munge.key",
                     f"--socket={r}/munge.sock", f"--pid-file={r}/munged.pid",
                     f"--log-file={r}/log/munged.log", f"--seed-file={r}/munged.seed"],
                    r / "munged.pid", "munged")
        self._start([_exe("slurmctld")], r / "slurmctld.pid", "slurmctld")
        self._start([_exe("slurmd"), "-N", self.node], r / "slurmd.pid", "slurmd")
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            q = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True,
                               env=self.env)
            if q.returncode == 0 and q.stdout.strip() == "idle":
                return self
            time.sleep(1)
        raise Unavailable("the node did not become idle: " + self.logs())

    def logs(self) -> str:
        out = []
        for f in sorted((self.root / "log").glob("*.log")):
            out.append(f"--- {f.name}\n" + f.read_text()[-1500:])
        return "\n".join(out)

    def stop(self) -> None:
        """End the daemons this cluster started (their pids, read from the pid files
        when they started), last started first."""
        for pid in reversed(self.pids):
            try:
                os.kill(pid, signal.SIGTERM)
                for _ in range(50):
                    os.kill(pid, 0)
                    time.sleep(0.1)
            except OSError:
                pass
        self.pids.clear()
        if self.linked and SYSTEM_CONF.is_symlink():
            SYSTEM_CONF.unlink()
        self.linked = False
