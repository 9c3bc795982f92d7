"""Pieces of the study report (`dustagg report DIR`, python/report.py): the page's tables and
numbers (page.py) and the 3-D view of one collision (viewer.py, with its three.js bundle in web/)."""
