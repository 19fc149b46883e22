"""Tests of the frate Python module (run by ctest: python_tests).

Needs PYTHONPATH=build/python; FRATE_BINARY (the frate command) and
FRATE_SOURCE_DIR are set by ctest, and default to build/frate and the
repository root.
"""

import copy
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import numpy as np

import frate

SOURCE = os.environ.get("FRATE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("FRATE_BINARY", os.path.join(SOURCE, "build", "frate"))
FRADX1 = os.path.join(SOURCE, "examples", "fradx1.nml")
FRADF1 = os.path.join(SOURCE, "examples", "fradf1.nml")
STUDY = os.path.join(SOURCE, "tests", "sweep", "mpi_study.toml")

# tests/sweep/mpi_study.toml as a dict
STUDY_DICT = {
    "title": "mpi check: roll against speed, short runs",
    "design": "grid",
    "set": {"STARTM": 1.0, "STOPTM": 2.0, "DEBUG": False},
    "track": {"joints": "staggered", "rail_length_ft": 39.0},
    "variables": {"speed_mph": "14:18:1"},
    "metric": [
        {"channel": "3.4", "stats": ["peak", "rms"]},
        {"kind": "separations"},
        {"kind": "min_wheel_load"},
    ],
}


def command_csv(deck_path, extra=()):
    """The command's timehistory.csv of a deck, as text lines."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([BINARY, "run", deck_path, "--out", out, "--quiet", *extra], check=True)
        with open(os.path.join(out, "timehistory.csv")) as f:
            return f.read().splitlines()


def shortest(x):
    """A double as write_csv writes it: the shortest text that reads back (fmt's {}), which is
    Python's repr without a trailing ".0"."""
    r = repr(float(x))
    return r[:-2] if r.endswith(".0") else r


def python_csv(result, head):
    """The same table from a Result, formatted as write_csv does: the command's note and
    header lines, then the step's time (rounded to 1 ns) and the values, shortest."""
    header = head[1]
    channels = {c["key"] + "_" + c["unit"]: c["key"] for c in result.channels()}
    cols = [result.channel(channels[h]) for h in header.split(",")[1:]]
    lines = list(head)
    for i, t in enumerate(result.t):
        lines.append(shortest(round(float(t) * 1e9) / 1e9) + "".join("," + shortest(c[i]) for c in cols))
    return lines


class Decks(unittest.TestCase):
    def test_programs_are_the_registry_kinds(self):
        self.assertEqual(frate.programs(), ["FRATX1", "FRATF1", "VEHICLE", "WHEELSET"])
        self.assertEqual(frate.read_deck(FRADX1, program="fratx1").program, "FRATX1")
        # a vehicle file is its own kind, by its name
        car = os.path.join(SOURCE, "examples", "vehicles", "boxcar-fratx1.toml")
        self.assertEqual(frate.read_deck(car).program, "VEHICLE")
        # a .toml with a top-level [wheelset] table is the WHEELSET kind's
        rig = os.path.join(SOURCE, "examples", "vehicles", "wickens-wheelset.toml")
        self.assertEqual(frate.read_deck(rig).program, "WHEELSET")
        with self.assertRaisesRegex(ValueError, "program must be 'FRATX1', 'FRATF1', 'VEHICLE', 'WHEELSET' or None, not 'FRATZ9'"):
            frate.read_deck(FRADX1, program="FRATZ9")

    def test_read_and_get_by_fortran_name(self):
        deck = frate.read_deck(FRADX1)
        self.assertEqual(deck.program, "FRATX1")
        self.assertEqual(deck["FFSB"], 2000.0)
        self.assertEqual(deck["STOPTM"], 19.0)

    def test_set_changes_the_value_and_copy_is_independent(self):
        deck = frate.read_deck(FRADX1)
        other = deck.copy()
        self.assertEqual(deck["K(4)"], 4.8e4)  # the deck's value
        deck["K(4)"] = 5.2e4
        self.assertEqual(deck["K(4)"], 5.2e4)
        self.assertEqual(other["K(4)"], 4.8e4)
        self.assertEqual(copy.deepcopy(deck)["K(4)"], 5.2e4)

    def test_unknown_variable_is_an_input_error_with_a_suggestion(self):
        deck = frate.read_deck(FRADX1)
        with self.assertRaises(frate.InputError) as cm:
            deck["FFSX"] = 1.0
        self.assertEqual(cm.exception.variable, "FFSX")
        self.assertIn("FFSB", str(cm.exception))  # the nearest known name
        with self.assertRaises(frate.InputError):
            deck["FFSX"]

    def test_a_rejected_value_leaves_the_deck_unchanged(self):
        deck = frate.read_deck(FRADX1)
        before = deck["DELTAT"]
        with self.assertRaises(frate.InputError) as cm:
            deck["DELTAT"] = 0.0
        self.assertEqual(cm.exception.variable, "DELTAT")
        self.assertEqual(deck["DELTAT"], before)

    def test_parse_error_names_file_line_group_variable(self):
        with open(os.path.join(SOURCE, "tests", "decks", "bad_negative_stiffness.nml")) as f:
            text = f.read()
        with self.assertRaises(frate.InputError) as cm:
            frate.parse_deck(text, "mine.nml")
        e = cm.exception
        self.assertEqual(e.file, "mine.nml")
        self.assertGreater(e.line, 0)
        self.assertEqual(e.group, "VEHIC")
        self.assertEqual(e.variable, "KLSB")
        self.assertTrue(str(e).startswith("mine.nml:%d" % e.line), str(e))
        self.assertIsInstance(e, frate.Error)

    def test_read_error_matches_the_command_message(self):
        path = os.path.join(SOURCE, "tests", "decks", "bad_unknown_variable.nml")
        with self.assertRaises(frate.InputError) as cm:
            frate.read_deck(path)
        cmd = subprocess.run([BINARY, "check", path], capture_output=True, text=True)
        self.assertEqual(cmd.returncode, 2)
        self.assertEqual(cmd.stderr.strip(), "frate: " + str(cm.exception))


class Runs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.deck = frate.read_deck(FRADX1)
        cls.result = frate.run(cls.deck)

    def test_fratx1_equals_the_command_csv_to_the_last_digit(self):
        lines = command_csv(FRADX1)
        r = frate.run(self.deck, every=self.deck.print_interval)
        self.assertEqual(python_csv(r, lines[:2]), lines)

    def test_fratf1_compat_1981_equals_the_command_csv(self):
        deck = frate.read_deck(FRADF1)
        lines = command_csv(FRADF1, ["--compat", "1981"])
        r = frate.run(deck, compat="1981", every=deck.print_interval)
        self.assertEqual(python_csv(r, lines[:2]), lines)

    def test_a_variable_set_from_python_runs_as_the_same_change_in_a_deck(self):
        with open(FRADX1) as f:
            text = f.read()
        self.assertIn("FFSB=2000.", text)
        with tempfile.TemporaryDirectory() as d:
            changed = os.path.join(d, "ffsb.nml")
            with open(changed, "w") as f:
                f.write(text.replace("FFSB=2000.", "FFSB=3500."))
            lines = command_csv(changed)
        deck = self.deck.copy()
        deck["FFSB"] = 3500.0
        r = frate.run(deck, every=deck.print_interval)
        self.assertEqual(python_csv(r, lines[:2]), lines)
        self.assertNotEqual(python_csv(frate.run(self.deck, every=deck.print_interval), lines[:2]), lines)

    def test_arrays_are_views_of_the_result(self):
        r = self.result
        for a in (r.t, r.state, r.rates, r.forces, r.inputs):
            self.assertFalse(a.flags.owndata)
            self.assertIs(a.base, r)
            self.assertFalse(a.flags.writeable)
            self.assertTrue(a.flags.c_contiguous)
        # the same memory each time, alive after the Result name is gone
        self.assertEqual(r.state.ctypes.data, r.state.ctypes.data)
        state = frate.run(self.deck, every=100).state
        self.assertTrue(np.isfinite(state).all())

    def test_shapes_and_names(self):
        r = self.result
        n = len(r)
        self.assertEqual(r.t.shape, (n,))
        self.assertEqual(r.state.shape, (n, 2 * len(r.dof_names)))
        self.assertEqual(r.state.shape[1], len(r.state_names))
        self.assertEqual(r.forces.shape, (n, len(r.force_names)))
        self.assertEqual(r.inputs.shape, (n, 12))
        self.assertEqual(r.dof_names[:3], ["X1", "X2", "X3"])
        # every step from STARTM = 9.5 to STOPTM = 19 at DELTAT = .005
        self.assertAlmostEqual(r.t[0], 9.5, places=9)
        self.assertAlmostEqual(r.t[-1], 19.0, places=9)
        self.assertEqual(n, 1901)

    def test_rates_of_displacements_are_the_velocities(self):
        r = self.result
        # y[2k+1]' = y[2k]: the displacement rate is the velocity column
        np.testing.assert_array_equal(r.rates[:, 1::2], r.state[:, 0::2])

    def test_channel_by_name_and_key_agree(self):
        r = self.result
        info = r.channel_info("3.4")
        self.assertEqual(info["unit"], "deg")
        np.testing.assert_array_equal(r.channel("3.4"), r.channel(info["key"]))
        # README: peak carbody roll of the documented model, every step, 1.430 deg
        self.assertAlmostEqual(float(np.max(np.abs(r.channel("3.4")))), 1.430, delta=5e-4)
        with self.assertRaises(KeyError):
            r.channel("99.9")

    def test_summary_is_the_command_summary(self):
        s = self.result.summary()
        self.assertEqual(s["program"], "FRATX1")
        self.assertEqual(s["fidelity"], "documented")
        self.assertEqual(s["frate_version"], frate.__version__)

    def test_numerical_error_has_time_dof_and_the_partial_result(self):
        deck = self.deck.copy()
        deck.update({"DELTAT": 0.5, "STARTM": 0.0})  # far beyond RK4's stability limit
        with self.assertRaises(frate.NumericalError) as cm:
            frate.run(deck)
        e = cm.exception
        self.assertGreater(e.time, 0.0)
        self.assertTrue(e.dof)
        self.assertIn(e.dof, str(e))
        self.assertIsInstance(e.result, frate.Result)

    def test_bad_arguments(self):
        with self.assertRaises(ValueError):
            frate.run(self.deck, compat="1982")
        with self.assertRaises(ValueError):
            frate.run(self.deck, every=0)

    def test_to_pandas(self):
        try:
            import pandas  # noqa: F401
        except ImportError:
            self.skipTest("pandas is not installed")
        df = self.result.to_pandas()
        self.assertEqual(len(df), len(self.result))
        np.testing.assert_array_equal(df["X1"].to_numpy(), self.result.state[:, 1])


class Sweeps(unittest.TestCase):
    def test_a_dict_study_equals_the_toml_file(self):
        deck = frate.read_deck(FRADX1)
        from_file = frate.sweep(deck, STUDY, jobs=2)
        from_dict = frate.sweep(deck, STUDY_DICT, jobs=2)
        self.assertEqual(len(from_file), 5)
        self.assertEqual(from_file, from_dict)
        self.assertEqual([row["speed_mph"] for row in from_file], [14.0, 15.0, 16.0, 17.0, 18.0])
        self.assertTrue(all(row["status"] == "ok" for row in from_file))

    def test_sweep_rows_equal_the_command_study_csv(self):
        deck = frate.read_deck(FRADX1)
        rows = frate.sweep(deck, STUDY, jobs=1)
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([BINARY, "sweep", FRADX1, STUDY, "--out", out, "--quiet", "--jobs", "1"], check=True)
            with open(os.path.join(out, "study.csv")) as f:
                lines = f.read().splitlines()
        header = [h.split(" [")[0] for h in lines[0].split(",")]  # "speed_mph [mph]": the name, then its unit
        self.assertEqual(lines[0].split(",")[1], "speed_mph [mph]")
        for row, line in zip(rows, lines[1:]):
            cells = line.split(",")
            for name, cell in zip(header, cells):
                if name in ("status", "message"):
                    self.assertEqual(str(row[name]), cell)
                else:
                    self.assertEqual(float(row[name]), float(cell), name)

    def test_monte_carlo_and_continuation_rows_equal_the_command_study_csv(self):
        deck = frate.read_deck(FRADX1)
        mc = os.path.join(SOURCE, "tests", "sweep", "mpi_mc_study.toml")
        rows = frate.sweep(deck, mc, jobs=2)
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([BINARY, "sweep", FRADX1, mc, "--out", out, "--quiet", "--jobs", "1"], check=True)
            with open(os.path.join(out, "study.csv")) as f:
                lines = f.read().splitlines()
        self.assertEqual(len(rows), len(lines) - 1)  # the stopping rule stops at the same batch
        # the command's columns carry their units ("speed_mph [mph]"); Python's keys are the names
        header = [h.split(" [")[0] for h in lines[0].split(",")]
        for row, line in zip(rows, lines[1:]):
            for name, cell in zip(header, line.split(",")):
                if name not in ("status", "message"):
                    self.assertEqual(float(row[name]), float(cell), name)
        study = dict(STUDY_DICT, design="continuation")
        study["variables"] = {"speed_mph": [18.0, 19.0, 20.0, 21.0]}
        cont = frate.sweep(deck, study)
        self.assertEqual([r["branch"] for r in cont], ["up"] * 4 + ["down"] * 4)
        self.assertEqual([r["speed_mph"] for r in cont], [18.0, 19.0, 20.0, 21.0, 21.0, 20.0, 19.0, 18.0])

    def test_bad_study_is_an_input_error(self):
        deck = frate.read_deck(FRADX1)
        bad = {k: v for k, v in STUDY_DICT.items() if k != "track"}
        bad["variables"] = {"NOSUCH": [1.0, 2.0]}
        with self.assertRaises(frate.InputError) as cm:
            frate.sweep(deck, bad)
        self.assertIn("NOSUCH", str(cm.exception))

    def test_jointed_track_is_the_manual_example(self):
        deck = frate.read_deck(FRADX1)
        track = frate.jointed_track(speed_mph=16, deck=deck)
        # track.hpp: 16 mph, L = 486 in, 39 ft rail -> FQ = 0.301 Hz, PHAS(4) = 186.9, PHAS(6) = 276.9
        self.assertAlmostEqual(track["FQ"], 16 * 22 / 15 / (2 * 39), places=12)
        self.assertAlmostEqual(track["PHAS"][3], 180 * 486 / (39 * 12), places=9)
        self.assertAlmostEqual(track["PHAS"][5], 180 * 486 / (39 * 12) + 90, places=9)
        with self.assertRaises(frate.InputError):
            frate.jointed_track(speed_mph=-1, deck=deck)


class Gil(unittest.TestCase):
    """A second Python thread makes progress while run() and sweep() work."""

    def progress_during(self, work):
        ticks = [0]
        stop = threading.Event()

        def counter():
            while not stop.is_set():
                ticks[0] += 1
                time.sleep(0.0005)

        th = threading.Thread(target=counter)
        th.start()
        time.sleep(0.01)
        before = ticks[0]
        t0 = time.perf_counter()
        work()
        elapsed = time.perf_counter() - t0
        during = ticks[0] - before
        stop.set()
        th.join()
        return during, elapsed

    def test_run_releases_the_gil(self):
        deck = frate.read_deck(FRADX1)
        deck["STOPTM"] = 400.0  # a long run, about 80000 steps
        during, elapsed = self.progress_during(lambda: frate.run(deck, every=1000))
        self.assertGreater(elapsed, 0.02)
        self.assertGreater(during, 3, "the counter thread was stopped for %.3f s" % elapsed)

    def test_ctrl_c_stops_a_run(self):
        import _thread
        deck = frate.read_deck(FRADX1)
        deck.update({"STOPTM": 100000.0, "DEBUG": False})  # 2e7 steps: about a minute uninterrupted
        timer = threading.Timer(0.2, _thread.interrupt_main)
        timer.start()
        t0 = time.perf_counter()
        with self.assertRaises(KeyboardInterrupt):
            frate.run(deck, every=1000000)
        timer.join()
        # stopped at a step through RunOptions::cancel, not at the end of the run
        self.assertLess(time.perf_counter() - t0, 20.0)

    def test_sweep_releases_the_gil(self):
        deck = frate.read_deck(FRADX1)
        study = dict(STUDY_DICT, set={"STARTM": 99.0, "STOPTM": 100.0, "DEBUG": False})  # 5 runs of 20000 steps
        during, elapsed = self.progress_during(lambda: frate.sweep(deck, study, jobs=1))
        self.assertGreater(elapsed, 0.02)
        self.assertGreater(during, 3, "the counter thread was stopped for %.3f s" % elapsed)


if __name__ == "__main__":
    sys.exit(unittest.main())
