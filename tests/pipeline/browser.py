"""Headless Chromium for the report tests: find (or install) it, take screenshots, and
read the rendered DOM.

Chromium runs offline: every request is sent to a closed port on the loopback
interface (``--proxy-server``) and every host name fails to resolve, so a report that
needed anything from the network would show it. Each call has its own fresh profile.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run",
         "--proxy-server=127.0.0.1:9", "--host-resolver-rules=MAP * ~NOTFOUND",
         "--hide-scrollbars"]


def chromium(install: bool = True) -> str | None:
    """Path of Debian's ``chromium``; installed with apt-get when missing, running as
    root and ``install`` is true. None if it cannot be had."""
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    if install and hasattr(os, "geteuid") and os.geteuid() == 0 and shutil.which("apt-get"):
        env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        for cmd in (["apt-get", "update"], ["apt-get", "install", "-y", "chromium"]):
            if subprocess.run(cmd, capture_output=True, env=env, timeout=900).returncode:
                return None
        return shutil.which("chromium")
    return None


def run(binary: str, url: str, *args: str, timeout: float = 150, attempts: int = 3) -> str:
    """Run Chromium on ``url`` with :data:`FLAGS`, a fresh profile and ``args``; stdout.

    The timeout only guards against a hung browser: a page takes seconds, but beside the
    other test worker's pipeline runs one took over 120 s to start. A browser that hangs
    is started again with a fresh profile, up to ``attempts`` times: headless Chromium
    with ``--virtual-time-budget`` has hung on pages it had rendered in every run before
    (a screenshot of the summary view, a DOM dump of a subcategory page), which is the
    browser's, not the report's. Each hang costs the suite the whole timeout, so it is
    kept near the slowest start seen rather than far above it."""
    for attempt in range(attempts):
        with tempfile.TemporaryDirectory(prefix="granular-chromium-") as profile:
            try:
                r = subprocess.run([binary, *FLAGS, f"--user-data-dir={profile}", *args, url],
                                   capture_output=True, text=True, timeout=timeout)
                break
            except subprocess.TimeoutExpired:
                if attempt + 1 == attempts:
                    raise
    if r.returncode != 0:
        raise RuntimeError(f"chromium failed ({r.returncode}): {r.stderr[-2000:]}")
    return r.stdout


def screenshot(binary: str, page: Path, png: Path, size: tuple[int, int] = (1400, 1000),
               budget_ms: int = 8000) -> Path:
    """Screenshot of a local page after ``budget_ms`` of (virtual) time."""
    png.parent.mkdir(parents=True, exist_ok=True)
    run(binary, page.resolve().as_uri(), f"--window-size={size[0]},{size[1]}",
        f"--virtual-time-budget={budget_ms}", f"--screenshot={png}")
    if not png.is_file() or png.stat().st_size == 0:
        raise RuntimeError(f"no screenshot written to {png}")
    return png


def dom(binary: str, page: Path, budget_ms: int = 8000) -> str:
    """The DOM of a local page after its scripts ran."""
    return run(binary, page.resolve().as_uri(), f"--virtual-time-budget={budget_ms}",
               "--dump-dom")


def report_results(report: Path) -> dict:
    """The ``results`` table a Snakemake HTML report embeds (path -> entry)."""
    text = report.read_text()
    m = re.search(r"var results = (\{.*?\});?\s*</script>", text, re.S)
    if not m:
        raise ValueError(f"{report}: no embedded results table")
    return json.loads(m.group(1))


# Appended to a copy of the report: decode every embedded image in the page itself and
# write what loaded into <pre id="granular-probe"> (read back through --dump-dom).
_PROBE = """
<script>
(function () {
  const entries = Object.entries(results).filter(([p, r]) => r.mime_type.startsWith("image/"));
  const out = {};
  let left = entries.length;
  const done = () => {
    const pre = document.createElement("pre");
    pre.id = "granular-probe";
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  };
  if (!left) { done(); }
  for (const [path, r] of entries) {
    const img = new Image();
    img.onload = () => { out[path] = [img.naturalWidth, img.naturalHeight]; if (!--left) done(); };
    img.onerror = () => { out[path] = [0, 0]; if (!--left) done(); };
    img.src = r.data_uri;
  }
})();
</script>
"""

# Appended to a copy of the report: open one result, as a click in the menu does.
_SHOW = """
<script>
setTimeout(function () {{
  app.showCategory({category});
  app.setView({{content: {content}, contentPath: results[{path}].data_uri}});
}}, 300);
</script>
"""


def _inject(text: str, snippet: str) -> str:
    """``text`` with ``snippet`` before its last ``</body>``."""
    head, sep, tail = text.rpartition("</body>")
    if not sep:
        raise ValueError("no </body> in the report")
    return head + snippet + sep + tail


def image_sizes(binary: str, report: Path, workdir: Path) -> dict[str, list[int]]:
    """Pixel size of every image of the report as the browser decoded it ([0, 0] for a
    broken image)."""
    probe = workdir / "report_probe.html"
    probe.write_text(_inject(report.read_text(), _PROBE))
    m = re.search(r'<pre id="granular-probe">(.*?)</pre>', dom(binary, probe), re.S)
    if not m:
        raise RuntimeError("the image probe did not finish in the page")
    return json.loads(m.group(1).replace("&quot;", '"').replace("&amp;", "&"))


def screenshot_result(binary: str, report: Path, path: str, category: str, png: Path,
                      workdir: Path, size: tuple[int, int] = (1400, 1000)) -> Path:
    """Screenshot of the report with one result (image or HTML page) open."""
    entry = report_results(report)[path]
    content = "img" if entry["mime_type"].startswith("image/") else "html"
    page = workdir / f"report_show_{Path(path).stem}.html"
    page.write_text(_inject(report.read_text(), _SHOW.format(
        category=json.dumps(category), content=json.dumps(content), path=json.dumps(path))))
    return screenshot(binary, page, png, size)


def subcategory_page(report: Path, category: str, subcategory: str, workdir: Path) -> Path:
    """A copy of the report that opens one sub-category's list of results."""
    page = workdir / "report_subcategory.html"
    page.write_text(_inject(report.read_text(), (
        "<script>setTimeout(function () { app.setView({navbarMode: 'subcategory', "
        f"category: {json.dumps(category)}, subcategory: {json.dumps(subcategory)}}}); "
        "}, 300);</script>")))
    return page
