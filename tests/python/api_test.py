#!/usr/bin/python3
"""The Python module as a Python user meets it: numpy results, docstrings on
everything public, a progress callback that can stop the search, and Ctrl-C
(SIGINT to the whole process group, as a terminal sends it) that stops solve
and hands back a front `rdopt verify` accepts. Run by ctest with PYTHONPATH
at the module: api_test.py ROOT RDOPT."""
import inspect
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

import rdopt

ROOT, RDOPT = sys.argv[1], sys.argv[2]
ARM = os.path.join(ROOT, "problems", "arm.yaml")
LENGTHS = [0.1, 0.05, 0.2, 0.1, 0.15, 0.045]


class Numpy(unittest.TestCase):
    def test_design_results_are_arrays(self):
        p = rdopt.load_problem(ARM)
        r = rdopt.evaluate(p, "P F O F O F", LENGTHS)
        self.assertIsInstance(r.lengths, np.ndarray)
        np.testing.assert_array_equal(r.lengths, LENGTHS)
        self.assertEqual(r.q.shape, (7, 5))
        for t, target in enumerate(r.targets):
            self.assertIsInstance(target.q, np.ndarray)
            np.testing.assert_array_equal(r.q[t], target.q)
        self.assertEqual(r.errors.shape, (7,))
        self.assertAlmostEqual(r.errors.sum(), r.e_task, places=12)
        self.assertEqual(r.dof, 5)
        # The pose at q is a 4x4 array: at q = 0 the chain hangs straight down -z by its total length.
        X = rdopt.forward_kinematics(p, "P F O F O F", LENGTHS, np.zeros(5))
        self.assertEqual(X.shape, (4, 4))
        np.testing.assert_allclose(X[:3, 3], [0, 0, -sum(LENGTHS)], atol=1e-15)
        lower, upper = rdopt.joint_limits(p, "P F O F O F", LENGTHS)
        np.testing.assert_allclose(upper, np.full(5, 0.75 * np.pi))

    def test_a_problem_shows_its_targets_root_and_chain_axis(self):
        # servo-pick.yaml's first target, as its file writes it: an axis target, the gripper pointing down.
        p = rdopt.load_problem(os.path.join(ROOT, "problems", "servo-pick.yaml"))
        t = p.targets[0]
        self.assertEqual((t.name, t.kind), ("bin-left", "axis"))
        np.testing.assert_array_equal(t.position, [0.25, 0.15, 0.05])
        np.testing.assert_array_equal(t.axis, [0, 0, -1])
        np.testing.assert_array_equal(t.pose[:3, 3], t.position)
        self.assertEqual(p.chain_axis, "+z")
        np.testing.assert_array_equal(p.root, np.eye(4))
        self.assertEqual([x.name for x in p.targets], p.target_names)
        # ARM's: pose targets whose rotation is a proper one; the tool ends there at the design's joint vector.
        arm = rdopt.load_problem(ARM)
        self.assertEqual(arm.chain_axis, "-z")
        R = arm.targets[2].rotation
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-15)
        self.assertAlmostEqual(np.linalg.det(R), 1.0, places=15)
        r = rdopt.evaluate(arm, "P F O F O F", LENGTHS)
        X = rdopt.forward_kinematics(arm, "P F O F O F", LENGTHS, r.q[4])
        self.assertLess(np.linalg.norm(X[:3, 3] - arm.targets[4].position), 1e-6)  # target 5: error 0 above

    def test_workers_zero_is_one_per_core_as_in_the_cli(self):
        p = rdopt.load_problem(ARM)
        one = rdopt.solve(p, budget=12, seed=3, workers=1)
        every = rdopt.solve(p, budget=12, seed=3, workers=0)
        self.assertEqual(one.points.tolist(), every.points.tolist())
        with self.assertRaises(ValueError):
            rdopt.solve(p, budget=12, workers=-1)

    def test_a_front_is_a_sequence_with_an_n_by_2_array(self):
        p = rdopt.load_problem(ARM)
        front = rdopt.solve(p, budget=12, seed=3, workers=1)
        self.assertIsInstance(front, rdopt.Front)
        self.assertEqual(front.points.shape, (len(front), 2))
        self.assertEqual([(d.e_task, d.e_design) for d in front], [tuple(row) for row in front.points])
        self.assertEqual(front[-1].modules, front.designs[len(front) - 1].modules)
        self.assertTrue(np.all(np.diff(front.points[:, 0]) >= 0), "by E_task")
        self.assertEqual(front.hypervolume, rdopt.hypervolume(front.points.tolist(), p.reference_point))
        self.assertFalse(front.interrupted or front.stopped_early)
        with self.assertRaises(IndexError):
            front[len(front)]


def fnv1a_hex(data):
    h = 0xCBF29CE484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h


class ReadBack(unittest.TestCase):
    """rdopt.load_front on a CLI run's folder, and on the same front in the
    large-front layout (written here from docs/spec.md: the per-target values
    as float64 in front.targets.f64)."""

    def test_load_front_reads_a_run_folder_and_a_targets_file(self):
        p = rdopt.load_problem(ARM)
        with tempfile.TemporaryDirectory() as d:
            run = os.path.join(d, "run")
            subprocess.run([RDOPT, "solve", "--problem", ARM, "--structures", "8", "--workers", "1", "--seed", "2",
                            "--out", run], check=True, capture_output=True)
            front = rdopt.load_front(run, p)
            j = json.load(open(os.path.join(run, "front.json")))
            self.assertEqual([(x["modules"], x["e_task"], x["e_design"]) for x in j["designs"]],
                             [(r.modules, r.e_task, r.e_design) for r in front])
            for x, r in zip(j["designs"], front):
                np.testing.assert_array_equal(np.array([t["q"] for t in x["targets"]]).reshape(r.q.shape), r.q)
            values = []
            for x in j["designs"]:
                x["targets_at"] = len(values)
                for t in x.pop("targets"):
                    values += [t["error"]] + t["q"]
            blob = np.array(values, dtype="<f8").tobytes()
            j["targets_file"] = {"name": "front.targets.f64", "bytes": len(blob), "fnv1a": fnv1a_hex(blob),
                                 "target_count": p.num_targets}
            big = os.path.join(d, "big")
            os.mkdir(big)
            json.dump(j, open(os.path.join(big, "front.json"), "w"))
            open(os.path.join(big, "front.targets.f64"), "wb").write(blob)
            again = rdopt.load_front(os.path.join(big, "front.json"), p)
            self.assertEqual(len(again), len(front))
            for a, b in zip(front, again):
                np.testing.assert_array_equal(a.q, b.q)
                np.testing.assert_array_equal(a.errors, b.errors)
                for ta, tb in zip(a.targets, b.targets):  # recomputed by FK where the file holds none
                    self.assertAlmostEqual(ta.position_error, tb.position_error, delta=1e-12)
                    self.assertAlmostEqual(ta.angle_error, tb.angle_error, delta=1e-12)
            with self.assertRaisesRegex(ValueError, "not of 'leg'"):
                rdopt.load_front(run, rdopt.load_problem(os.path.join(ROOT, "problems", "leg.yaml")))
            open(os.path.join(big, "front.targets.f64"), "wb").write(blob[:-1] + bytes([blob[-1] ^ 1]))
            with self.assertRaisesRegex(ValueError, "hash differs"):
                rdopt.load_front(big, p)


class Loads(unittest.TestCase):
    def test_static_torques_of_a_pitch_holding_a_payload_are_worked_out_by_hand(self):
        # P standing on +z, L = 0.4 (2 kg/m of link), 0.5 kg at the tip, turned level: its distal link
        # (0.4 kg, 0.1 m out) and the payload (0.2 m out) are held with -(0.04 + 0.1) * 9.81 N m.
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "p.yaml")
            with open(path, "w") as f:
                f.write("chain_axis: +z\nmodules: 1\npayload: {mass: 0.5}\n"
                        "targets:\n  - {position: [0.2, 0, 0.2], kind: position}\n")
            p = rdopt.load_problem(path)
        tau = rdopt.static_torques(p, "P", [0.4], np.array([np.pi / 2]))
        self.assertEqual(tau.shape, (1,))
        self.assertAlmostEqual(tau[0], -(0.4 * 0.1 + 0.5 * 0.2) * 9.81, delta=1e-12)
        with self.assertRaisesRegex(ValueError, "q has 2 values"):
            rdopt.static_torques(p, "P", [0.4], np.zeros(2))

    def test_a_design_of_a_task_with_efforts_carries_its_joints_loads(self):
        # servo-pick-load: Dynamixel servos (efforts from their data sheets) and a 0.5 kg part. Each joint's
        # load is its largest |torque| over the targets, at the target it names, over its effort: recomputed
        # here from static_torques at the design's own joint vectors.
        p = rdopt.load_problem(os.path.join(ROOT, "problems", "servo-pick-load.yaml"))
        d = rdopt.evaluate(p, "TwL HyL K Hy Hx", [0.1, 0.085, 0.3, 0.065, 0.065], seed=1)
        self.assertEqual(len(d.loads), 4)
        tau = np.array([rdopt.static_torques(p, d.modules, d.lengths, q) for q in d.q])  # targets x joints
        for j, load in enumerate(d.loads):
            t = int(np.argmax(np.abs(tau[:, j])))
            self.assertEqual(load["target"], t)
            self.assertAlmostEqual(load["torque"], tau[t, j], delta=1e-12)
            self.assertAlmostEqual(load["load"], abs(tau[t, j]) / load["effort"], delta=1e-12)
        self.assertEqual([l["effort"] for l in d.loads], [10.6, 10.6, 3.4, 3.4])
        self.assertLessEqual(d.max_load, 1 + 1e-7)  # every pose held within the limits
        self.assertEqual(d.max_load, max(l["load"] for l in d.loads))
        self.assertEqual(rdopt.evaluate(rdopt.load_problem(ARM), "P F O F O F", [0.1] * 6).max_load, None)

    def test_a_design_of_a_task_with_a_workcell_names_its_closest_pairs(self):
        # bookshelf: every pose keeps its links 1 cm from the boards and from themselves; each target's
        # closest pair names a link and an obstacle of the file (or another link), the least of them the
        # design's clearance.
        p = rdopt.load_problem(os.path.join(ROOT, "problems", "bookshelf.yaml"))
        d = rdopt.evaluate(p, "F R F P F", [0.1392, 0.1034, 0.0118, 0.2679, 0.3555], seed=1)
        self.assertEqual([c["target"] for c in d.closest], [0, 1, 2, 3])
        obstacles = {"bottom-board", "middle-board", "top-board", "left-side", "right-side", "back", "floor"}
        for c in d.closest:
            self.assertRegex(c["link"], r"^m[1-5]_")
            self.assertTrue(c["other"] in obstacles or c["other"].startswith("m"), c)
        self.assertEqual(d.clearance, min(c["distance"] for c in d.closest))
        self.assertGreaterEqual(d.clearance, 0.01 - 1e-9)
        free = rdopt.evaluate(rdopt.load_problem(ARM), "P F O F O F", [0.1] * 6)
        self.assertEqual((free.closest, free.clearance), ([], None))


class RunFolder(unittest.TestCase):
    """Front.write_run_folder: the run folder rdopt solve writes, from Python;
    the command line reads it back."""

    def test_a_solved_front_writes_a_run_folder_the_cli_reads(self):
        p = rdopt.load_problem(ARM)
        front = rdopt.solve(p, budget=8, seed=2, workers=1)
        with tempfile.TemporaryDirectory() as d:
            run = os.path.join(d, "run")
            front.write_run_folder(run, p)
            for name in ["front.json", "trials.csv", "history.csv", "structures.csv", "report.html", "front.svg",
                         "problem/files.json"]:
                self.assertTrue(os.path.exists(os.path.join(run, name)), name)
            j = json.load(open(os.path.join(run, "front.json")))
            self.assertEqual([(x["modules"], x["e_task"]) for x in j["designs"]],
                             [(r.modules, r.e_task) for r in front])
            self.assertIn("(Python module)", j["made_by"])
            with open(os.path.join(run, "trials.csv")) as f:  # the search's records: every front design's trial
                rows = f.read().splitlines()
            self.assertTrue(rows[0].startswith("trial,generation,modules"))
            self.assertGreaterEqual(len(rows) - 1, len(front))
            html = open(os.path.join(run, "report.html")).read()
            self.assertIn("8 structures", html)
            v = subprocess.run([RDOPT, "verify", run], capture_output=True, text=True)
            self.assertEqual(v.returncode, 0, v.stdout + v.stderr)
            show = subprocess.run([RDOPT, "show", run], capture_output=True, text=True)
            self.assertEqual(show.returncode, 0, show.stderr)
            with self.assertRaisesRegex(rdopt.RunFolderError, "already holds a run"):
                front.write_run_folder(run, p)
            self.assertTrue(issubclass(rdopt.RunFolderError, OSError))
            with self.assertRaisesRegex(ValueError, "content hash"):
                front.write_run_folder(os.path.join(d, "other"), rdopt.load_problem(os.path.join(ROOT, "problems",
                                                                                               "leg.yaml")))
            # The same plot as the report's front.svg, with marks over it.
            self.assertEqual(front.plot_svg(p, title="Front of arm - hybrid (8 structures, seed 2)"),
                             open(os.path.join(run, "front.svg")).read())
            self.assertIn(">(X) a mark</text>", front.plot_svg(p, marks=[("(X) a mark", 0.5, 3.0)]))
            lean = os.path.join(d, "lean")
            front.write_run_folder(lean, p, report=False)
            self.assertTrue(os.path.exists(os.path.join(lean, "front.json")))
            self.assertFalse(os.path.exists(os.path.join(lean, "report.html")))


class Docs(unittest.TestCase):
    def test_every_public_function_class_and_property_has_a_docstring(self):
        self.assertRegex(rdopt.__version__, r"^\d+\.\d+\.\d+")
        self.assertTrue(rdopt.__doc__)
        for name, obj in vars(rdopt).items():
            if name.startswith("_"):
                continue
            self.assertTrue((obj.__doc__ or "").strip(), f"rdopt.{name} has no docstring")
            if not inspect.isclass(obj):
                continue
            for attr, member in vars(obj).items():
                if attr.startswith("_"):
                    continue
                self.assertTrue((getattr(member, "__doc__", "") or "").strip(), f"rdopt.{name}.{attr} has no docstring")
        self.assertIn("progress", rdopt.solve.__doc__)


class Progress(unittest.TestCase):
    def test_the_callback_sees_each_generation_and_false_stops_the_search(self):
        p = rdopt.load_problem(ARM)
        seen = []
        front = rdopt.solve(p, budget=200, seed=3, workers=1, progress=lambda s: seen.append(s.trials) or s.trials < 20)
        self.assertTrue(front.stopped_early)
        self.assertGreaterEqual(seen[-1], 20)
        self.assertLess(seen[-1], 200)
        self.assertEqual(seen, sorted(seen))
        self.assertLess(front.evaluations, 200)

    def test_an_exception_in_the_callback_stops_the_search_and_is_raised(self):
        p = rdopt.load_problem(ARM)

        def bad(s):
            raise RuntimeError("from the callback")
        with self.assertRaisesRegex(RuntimeError, "from the callback"):
            rdopt.solve(p, method="blackbox", budget=500, seed=1, workers=1, progress=bad)
        with self.assertRaises(TypeError):
            rdopt.solve(p, budget=5, progress=3)


CHILD = """
import sys, rdopt
p = rdopt.load_problem(sys.argv[1])
print("ready", flush=True)
try:
    rdopt.solve(p, method=sys.argv[3], time=120, seed=1, workers=2)
    print("finished", flush=True)
except rdopt.Interrupted as e:
    assert isinstance(e, KeyboardInterrupt) and e.front.interrupted
    open(sys.argv[2], "w").write(e.front.to_json())
    print("interrupted", len(e.front), flush=True)
"""


class CtrlC(unittest.TestCase):
    def test_sigint_stops_solve_and_the_front_so_far_verifies(self):
        for method in ("hybrid", "blackbox"):
            with tempfile.TemporaryDirectory() as d:
                out = os.path.join(d, "front.json")
                child = subprocess.Popen(["/usr/bin/python3", "-c", CHILD, ARM, out, method], stdout=subprocess.PIPE,
                                         text=True, start_new_session=True, env=dict(os.environ))
                self.assertEqual(child.stdout.readline().strip(), "ready")
                time.sleep(4)
                sent = time.monotonic()
                os.killpg(child.pid, signal.SIGINT)
                rest = child.communicate(timeout=60)[0]
                latency = time.monotonic() - sent
                print(f"{method}: SIGINT to exit {latency:.2f} s; {rest.strip()}", file=sys.stderr)
                self.assertEqual(child.returncode, 0, rest)
                self.assertTrue(rest.startswith("interrupted"), rest)
                self.assertLess(latency, 30, "stopped long before the 120-s budget")
                v = subprocess.run([RDOPT, "verify", out, "--problem", ARM], capture_output=True, text=True)
                self.assertEqual(v.returncode, 0, v.stdout + v.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
