"""sedsph_study: studies (several runs of a case) from scene files to a report folder.

Pure-Python modules (tomllib, json, csv) that read only what the tools write: summary.json, the CSV files of
extract-profile and extract-report, the sedsph experiment CSV (docs/extract.md). `plots` needs numpy and
matplotlib (Debian's, under /usr/bin/python3); `experiment` and `runinfo` are also used by pvstate/ under
pvbatch, so they import nothing beyond the standard library.
"""
import os

# The repository: scripts/sedsph_study/__init__.py -> the folder holding scripts/, pvstate/, cases/.
REPO_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class StudyError(Exception):
    """A bad input or a failed step, with a message that names the file, the key and the valid choices."""
