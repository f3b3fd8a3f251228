"""Fill numba's cache of the kernel before the study jobs (granular.studies.warmup)."""

import logging
import sys

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(message)s")
try:
    from granular.studies.warmup import main, warm, warm_in_two

    # with two cores (Snakemake gives fewer where it runs with fewer) the kernel's two
    # halves are compiled side by side
    main([snakemake.output[0]], fill=warm_in_two if snakemake.threads >= 2 else warm)
except Exception as exc:  # the kernel itself fails: one line here, the traceback in the log
    logging.exception("warm-up failed")
    sys.exit(f"granular: the kernel's warm-up failed ({exc}); see {snakemake.log[0]}")
