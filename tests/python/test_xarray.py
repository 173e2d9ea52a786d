#!/usr/bin/python3
"""What a Python user does with sphtube's outputs, with Debian's xarray and
pandas: open a run's netCDF file, compute with its fields and statistics,
and read a CSV snapshot exactly; then run docs/PYTHON.md's blocks as its
reader would. Usage: test_xarray.py SPHTUBE_BINARY PYTHON_MD"""
import os
import re
import subprocess
import sys
import tempfile

import numpy
import pandas
import xarray


def sh(command, cwd):
    subprocess.run(command, shell=True, check=True, cwd=cwd)


def main(binary):
    failures = []

    def check(condition, what):
        if not condition:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        sh(f"'{binary}' init -n 80 | '{binary}' -q run --every 0.05 -o run.nc", tmp)
        sh(f"'{binary}' convert run.nc --snapshot 3 -o last.csv", tmp)
        with xarray.open_dataset(os.path.join(tmp, "run.nc")) as ds:
            check(ds.rho.dims == ("time", "particle"), f"rho has dims {ds.rho.dims}")
            check(numpy.allclose(ds.time.values, [0.05, 0.1, 0.15, 0.2], rtol=0, atol=1e-15),
                  f"times {ds.time.values}")
            # The run statistics are numbers over time, status is text.
            for name in ("steps", "energy_drift", "momentum_drift", "wall_seconds", "dt_allowed"):
                check(name in ds and ds[name].dims == ("time",) and ds[name].dtype == numpy.float64,
                      f"{name} is not a double over time")
            check(list(ds.status.values) == ["ok"] * 4, f"status {list(ds.status.values)}")
            check(bool((ds.steps.diff("time") > 0).all()), "steps do not grow")
            # CF names: the scene as attributes of letters, digits and '_'.
            check(ds.attrs.get("scene_gamma") == "1.4", "no scene_gamma attribute")
            check(ds.attrs.get("viscosity_alpha_min") == "0.1", "no viscosity_alpha_min attribute")
            check(not any("." in key for key in ds.attrs), "an attribute name has a '.'")
            # Physics through xarray: mass is conserved exactly, energy to
            # the run's own drift.
            mass = ds.m.sum("particle")
            check(float(abs(mass - mass[0]).max()) == 0.0, "total mass changes")
            # energy_drift is relative to the energy at t = 0, which the
            # first snapshot's energy and drift give (measured: they agree
            # to 3.2e-16, round-off of the sums).
            energy = (ds.m * (0.5 * ds.v**2 + ds.u)).sum("particle")
            initial = float(energy[0] / (1.0 + ds.energy_drift[0]))
            drift = float((energy[-1] - initial) / initial)
            reported = float(ds.energy_drift[-1])
            check(abs(drift - reported) < 1e-13, f"energy drift {drift} is not the reported {reported}")
            rho_last = ds.rho.isel(time=-1).values
        # A CSV snapshot reads into pandas to the last bit.
        frame = pandas.read_csv(os.path.join(tmp, "last.csv"), comment="#", float_precision="round_trip")
        check(list(frame.columns[:8]) == ["x", "v", "m", "h", "rho", "u", "p", "cs"], f"columns {list(frame.columns)}")
        check(numpy.array_equal(frame.rho.values, rho_last), "the CSV's rho is not the netCDF file's")

    return failures


def run_page(binary, page):
    """The ```sh blocks of the page with sphtube on PATH, then its ```python
    blocks as one script, in a scratch directory; what they leave."""
    failures = []
    text = open(page, encoding="utf-8").read()
    blocks = re.findall(r"^```(sh|python)\n(.*?)^```$", text, re.S | re.M)
    shell = [code for kind, code in blocks if kind == "sh"]
    python = [code for kind, code in blocks if kind == "python"]
    if not shell or not python:
        return [f"{page}: no sh or no python block"]
    with tempfile.TemporaryDirectory() as tmp:
        os.mkdir(os.path.join(tmp, "bin"))
        os.symlink(os.path.abspath(binary), os.path.join(tmp, "bin", "sphtube"))
        env = dict(os.environ, PATH=os.path.join(tmp, "bin") + os.pathsep + os.environ["PATH"])
        for code in shell:
            done = subprocess.run(["bash", "-euo", "pipefail", "-c", code], cwd=tmp, env=env,
                                  capture_output=True, text=True)
            if done.returncode != 0:
                failures.append(f"{page}: sh block failed: {done.stderr.strip()}")
        done = subprocess.run([sys.executable, "-c", "\n".join(python)], cwd=tmp, capture_output=True, text=True)
        if done.returncode != 0:
            failures.append(f"{page}: python blocks failed: {done.stderr.strip()[-500:]}")
        picture = os.path.join(tmp, "rho.png")
        if not os.path.exists(picture) or open(picture, "rb").read(8) != b"\x89PNG\r\n\x1a\n":
            failures.append(f"{page}: the xarray block drew no rho.png")
        elif os.path.getsize(picture) < 10000:
            failures.append(f"{page}: rho.png is only {os.path.getsize(picture)} bytes")
        if "largest |momentum - boundary impulse|" not in done.stdout:
            failures.append(f"{page}: the totals block printed nothing")
    return failures


def report(failures):
    for failure in failures:
        print(f"FAIL: {failure}")
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(report(main(sys.argv[1]) + run_page(sys.argv[1], sys.argv[2])))
