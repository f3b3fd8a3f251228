"""Fill numba's cache of the kernel before the study jobs (granular.studies.warmup)."""

import logging
import sys

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO,
                    format="%(asctime)s %(message)s")
try:
    from granular.studies.warmup import main

    main([snakemake.output[0]])
except Exception as exc:  # the kernel itself fails: one line here, the traceback in the log
    logging.exception("warm-up failed")
    sys.exit(f"granular: the kernel's warm-up failed ({exc}); see {snakemake.log[0]}")
