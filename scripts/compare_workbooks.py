"""Compare two workbooks cell by cell: ``python3 scripts/compare_workbooks.py OLD.xlsx NEW.xlsx [N]``.

Prints the number of cells and how many differ, then up to N of them (sheet, cell, old, new); two NaN
cells count as equal. Issue 11 used it to show the Excel report unchanged by the result model.
"""

import math
import sys

import openpyxl


def cells(path):
    """(sheet names, {(sheet, cell): value}) of the non-empty cells of a workbook."""
    wb = openpyxl.load_workbook(path)
    out = {}
    for ws in wb.worksheets:
        for row in ws.iter_rows():
            for c in row:
                if c.value is not None:
                    out[(ws.title, c.coordinate)] = c.value
    return [ws.title for ws in wb.worksheets], out


def same(a, b):
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def main(old, new, n=10):
    old_sheets, a = cells(old)
    new_sheets, b = cells(new)
    if old_sheets != new_sheets:
        print("sheets differ:", old_sheets, new_sheets)
    keys = sorted(set(a) | set(b))
    diff = [(k, a.get(k), b.get(k)) for k in keys if not same(a.get(k), b.get(k))]
    print(f"{new}: {len(keys)} cells, {len(diff)} differ")
    for d in diff[:n]:
        print("  ", d)
    return len(diff)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 10)
