#!/usr/bin/env python3
"""Compare evd's SAS areas with FreeSASA's on the same balls (centres, radii, probe).

Usage:
  check-sasa.py [--evd BIN] [--probe P] [--sas-points N] FILE   run `BIN contacts --atoms` on
                                         FILE (.pdb/.cif/.xyzr; ProtOr radii for structures)
  check-sasa.py --table TSV [--probe P]  read `x y z r sas` rows (tab-separated, `#` comments)

FreeSASA computes the same balls with Lee-Richards at 0.01 A slices (--algorithm sr: Shrake-
Rupley with 5000 points). Checks (exit status 1 when one fails, 2 when FreeSASA is missing):
  - total SAS area: relative difference < 1 %;
  - exposed atoms (FreeSASA area >= 5 A^2): 95th percentile of the relative difference < 3 %
    and every one within 10 %;
  - buried atoms (FreeSASA area 0): evd's area < 1 A^2.
"""
import argparse
import subprocess
import sys


def evd_table(evd, path, probe, points):
    out = subprocess.run(
        [evd, "contacts", "--atoms", "--probe", str(probe), "--sas-points", str(points), path],
        check=True, capture_output=True, text=True).stdout
    atoms = subprocess.run([evd, "atoms", path], check=True, capture_output=True, text=True).stdout
    xyz = {}
    for line in atoms.splitlines():
        f = line.split("\t")
        if line.startswith("#") or f[0] == "index":
            continue
        xyz[int(f[0])] = (float(f[8]), float(f[9]), float(f[10]), float(f[11]))
    rows = []
    for line in out.splitlines():
        f = line.split("\t")
        if line.startswith("#") or f[0] == "index":
            continue
        i = int(f[0])
        rows.append(xyz[i] + (float(f[8]),))
    return rows


def read_table(path):
    rows = []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            rows.append(tuple(float(v) for v in line.split()[:5]))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file", nargs="?")
    ap.add_argument("--table")
    ap.add_argument("--evd", default="evd")
    ap.add_argument("--probe", type=float, default=1.4)
    ap.add_argument("--sas-points", type=int, default=2000)
    ap.add_argument("--algorithm", choices=["lr", "sr"], default="lr")
    a = ap.parse_args()
    try:
        import freesasa
    except ImportError as e:
        print(f"check-sasa: SKIP: freesasa is not importable ({e}); pip install freesasa")
        return 2
    if a.table:
        rows, name = read_table(a.table), a.table
    elif a.file:
        rows, name = evd_table(a.evd, a.file, a.probe, a.sas_points), a.file
    else:
        ap.error("FILE or --table needed")
    coords = [c for r in rows for c in r[:3]]
    radii = [r[3] for r in rows]
    if a.algorithm == "lr":
        params = freesasa.Parameters({"algorithm": freesasa.LeeRichards, "probe-radius": a.probe,
                                      "n-slices": 200})
    else:
        params = freesasa.Parameters({"algorithm": freesasa.ShrakeRupley, "probe-radius": a.probe,
                                      "n-points": 5000})
    res = freesasa.calcCoord(coords, radii, params)
    ref = [res.atomArea(i) for i in range(len(rows))]
    ours = [r[4] for r in rows]
    total_ref, total_ours = sum(ref), sum(ours)
    total_rel = abs(total_ours - total_ref) / total_ref
    exposed = [(abs(o - f) / f, i) for i, (o, f) in enumerate(zip(ours, ref)) if f >= 5.0]
    exposed.sort()
    p95 = exposed[int(0.95 * (len(exposed) - 1))][0] if exposed else 0.0
    worst, worst_i = exposed[-1] if exposed else (0.0, -1)
    buried = [o for o, f in zip(ours, ref) if f == 0.0]
    buried_max = max(buried) if buried else 0.0
    print(f"check-sasa: {name}: {len(rows)} atoms, probe {a.probe}, FreeSASA {a.algorithm}")
    print(f"  total SAS: evd {total_ours:.2f}  FreeSASA {total_ref:.2f}  rel. diff {100 * total_rel:.3f} %")
    print(f"  exposed atoms (>= 5 A^2): {len(exposed)}; rel. diff median "
          f"{100 * exposed[len(exposed) // 2][0]:.2f} %, 95th pct {100 * p95:.2f} %, "
          f"max {100 * worst:.2f} % (atom {worst_i}: evd {ours[worst_i]:.3f} FreeSASA {ref[worst_i]:.3f})")
    print(f"  buried atoms (FreeSASA 0): {len(buried)}; evd max {buried_max:.4f} A^2")
    ok = total_rel < 0.01 and p95 < 0.03 and worst < 0.10 and buried_max < 1.0
    print("  PASS" if ok else "  FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
