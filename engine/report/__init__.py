"""Reports and exports: the Excel workbook, JSON and CSV (schema in ``docs/report.md``), atomic writes.

Typical use::

    from seasheet.engine import report
    content = report.build_content(hull, conditions, formula=fr, strip=sr)
    report.write_excel("report.xlsx", content)
    report.write_json("results.json", content)
    report.write_csv("results.csv", content)
"""

from .atomic import atomic_open, atomic_write_bytes, atomic_write_text, check_target
from .content import Comparison, ReportContent, Series, build_content
from .excel import workbook, write_excel
from .export import SCHEMA, SCHEMA_VERSION, as_dict, csv_text, json_text, read_csv, write_csv, write_json

__all__ = [
    "SCHEMA", "SCHEMA_VERSION", "Comparison", "ReportContent", "Series", "as_dict", "atomic_open",
    "atomic_write_bytes", "atomic_write_text", "build_content", "check_target", "csv_text", "json_text",
    "read_csv", "workbook", "write_csv", "write_excel", "write_json",
]
