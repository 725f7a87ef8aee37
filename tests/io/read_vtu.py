#!/usr/bin/python3
"""Reads a snapshot file undex wrote, with VTK's own XML reader, and prints what VTK found
as one JSON object on stdout (for tests/io/test_vtu_writer.cpp, and to check a run by hand).

    read_vtu.py FILE.vtu [--summary]   points, cells, cell types, TimeValue, coordinates and
                                       every point-data array (name, type, components,
                                       values); --summary: each array's min and max instead
    read_vtu.py FILE.pvd [--summary]   the collection's datasets in order: timestep, file,
                                       and what reading that file gives (as above)

Exits 2 when VTK cannot be imported (install python3-vtk9), 1 when VTK reports an error.
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError as e:
    print(f"read_vtu.py: cannot import VTK with {sys.executable} ({e}); "
          "install the Debian package python3-vtk9", file=sys.stderr)
    sys.exit(2)


def number(x):
    """JSON has no nan: write it as null."""
    return None if isinstance(x, float) and math.isnan(x) else x


def read_vtu(path, summary):
    reader = vtkXMLUnstructuredGridReader()
    errors = []
    reader.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    reader.SetFileName(path)
    reader.Update()
    if errors or reader.GetErrorCode():
        print(f"read_vtu.py: VTK could not read {path}", file=sys.stderr)
        sys.exit(1)
    grid = reader.GetOutput()
    n, nc = grid.GetNumberOfPoints(), grid.GetNumberOfCells()
    out = {"points": n, "cells": nc, "cell_types": sorted({grid.GetCellType(i) for i in range(nc)})}
    time = grid.GetFieldData().GetArray("TimeValue")
    out["time_value"] = time.GetValue(0) if time is not None else None
    coords = [c for i in range(n) for c in grid.GetPoint(i)]
    fields = {}
    data = grid.GetPointData()
    for a in range(data.GetNumberOfArrays()):
        arr = data.GetArray(a)
        comps = arr.GetNumberOfComponents()
        values = [arr.GetComponent(i, c) for i in range(arr.GetNumberOfTuples()) for c in range(comps)]
        if arr.GetDataTypeAsString() != "double":
            values = [int(v) for v in values]
        field = {"type": arr.GetDataTypeAsString(), "components": comps}
        if summary:
            field.update(min=min(values, default=None), max=max(values, default=None))
        else:
            field["values"] = [number(v) for v in values]
        fields[arr.GetName()] = field
    out["field_order"] = list(fields)
    out["fields"] = fields
    if summary:
        out["coordinate_range"] = [[min(coords[k::3], default=None), max(coords[k::3], default=None)]
                                   for k in range(3)]
    else:
        out["coordinates"] = coords
    return out


def read_pvd(path, summary):
    root = ET.parse(path).getroot()
    if root.get("type") != "Collection":
        print(f"read_vtu.py: {path} is not a VTK Collection", file=sys.stderr)
        sys.exit(1)
    base = os.path.dirname(path)
    datasets = []
    for ds in root.iter("DataSet"):
        entry = {"timestep": float(ds.get("timestep")), "file": ds.get("file")}
        entry.update(read_vtu(os.path.join(base, ds.get("file")), summary))
        datasets.append(entry)
    return {"datasets": datasets}


def main():
    args = [a for a in sys.argv[1:] if a != "--summary"]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        sys.exit(1)
    summary = "--summary" in sys.argv
    path = args[0]
    result = read_pvd(path, summary) if path.endswith(".pvd") else read_vtu(path, summary)
    json.dump(result, sys.stdout)
    print()


if __name__ == "__main__":
    main()
