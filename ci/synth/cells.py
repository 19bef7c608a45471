#!/usr/bin/env python3
"""Resource classes of a Yosys map (synth_xilinx -family xcup `stat`), defined once for
ci/synth.sh's tables and ci/energy.py.

    ci/synth/cells.py STAT   prints "LUT FF DSP BRAM36 BRAM18" of the cells after the first
                             "Number of cells" line of STAT (LUT: LUTs, SRLs and LUTRAM by the
                             LUTs a LUTRAM cell occupies)
"""
import re
import sys

# LUTs a LUTRAM primitive occupies (UG574).
LUTRAM_LUTS = {"RAM16X1D": 2, "RAM32X1D": 2, "RAM64X1D": 2, "RAM128X1D": 4, "RAM256X1D": 8, "RAM32M": 4,
               "RAM32M16": 8, "RAM64M": 4, "RAM64M8": 8, "RAM32X1S": 1, "RAM64X1S": 1, "RAM128X1S": 2,
               "RAM256X1S": 4, "RAM512X1S": 8}


def classes_of(cells):
    """Cell counts {type: n} -> resource classes (BRAM in RAMB36 units)."""
    out = {"lut": 0.0, "lutram": 0.0, "ff": 0.0, "dsp": 0.0, "bram": 0.0, "bram36": 0, "bram18": 0, "carry": 0.0}
    for cell, n in cells.items():
        if re.fullmatch(r"LUT[1-6]|SRL16E|SRLC32E", cell):
            out["lut"] += n
        elif cell in LUTRAM_LUTS or re.fullmatch(r"RAM\d+\w*", cell):
            out["lutram"] += n * LUTRAM_LUTS.get(cell, 1)
        elif re.fullmatch(r"FD\w*", cell):
            out["ff"] += n
        elif cell == "DSP48E2":
            out["dsp"] += n
        elif cell == "RAMB36E2":
            out["bram"] += n
            out["bram36"] += n
        elif cell == "RAMB18E2":
            out["bram"] += 0.5 * n
            out["bram18"] += n
        elif cell == "CARRY8":
            out["carry"] += n
    return out


def cells_of_stat(path):
    cells, seen = {}, False
    for line in open(path):
        if "Number of cells" in line:
            seen = True
            continue
        m = re.match(r"\s+([A-Za-z_$][\w$]*)\s+(\d+)\s*$", line)
        if seen and m:
            cells[m.group(1)] = cells.get(m.group(1), 0) + int(m.group(2))
    return cells


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: cells.py STAT")
    c = classes_of(cells_of_stat(sys.argv[1]))
    print("%d %d %d %d %d" % (c["lut"] + c["lutram"], c["ff"], c["dsp"], c["bram36"], c["bram18"]))
