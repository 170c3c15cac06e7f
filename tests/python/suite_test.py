#!/usr/bin/python3
"""The benchmark suite's tasks (bench/suite/tasks/) are what their seeded
generator writes, byte for byte; every one loads with 4-12 targets; and each
task made from a hidden design (the poses of that design at random joint
vectors) is reached by it: at the lengths in the file's comment, IK with 400
starts finds every target within its 1e-6 tolerance."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

ROOT = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.dirname(__file__)))
TASKS = os.path.join(ROOT, "bench", "suite", "tasks")

import rdopt  # noqa: E402


class Suite(unittest.TestCase):
    def test_the_generator_writes_the_committed_tasks(self):
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([sys.executable, os.path.join(ROOT, "bench", "suite", "make_tasks.py"), "--out", out],
                           check=True, stdout=subprocess.DEVNULL)
            made = sorted(os.listdir(out))
            self.assertEqual(made, sorted(f for f in os.listdir(TASKS) if f.endswith(".yaml")))
            self.assertGreaterEqual(len(made), 12)
            for name in made:
                with open(os.path.join(out, name)) as a, open(os.path.join(TASKS, name)) as b:
                    self.assertEqual(a.read(), b.read(), name)

    def test_every_task_loads_and_each_hidden_design_reaches_its_targets(self):
        hidden = 0
        for name in sorted(os.listdir(TASKS)):
            path = os.path.join(TASKS, name)
            p = rdopt.load_problem(path)
            self.assertTrue(4 <= p.num_targets <= 12, name)
            with open(path) as f:
                m = re.search(r'hidden design "([^"]+)" \(lengths ([^)]+)\)', f.read())
            if not m:
                continue
            hidden += 1
            r = rdopt.evaluate(p, m[1], [float(x) for x in m[2].split()], starts=400)
            self.assertEqual(len(r.targets), p.num_targets)
            for i, t in enumerate(r.targets):
                self.assertLess(t.error, 1e-6, f"{name}: target {i + 1}")
        self.assertGreaterEqual(hidden, 6)


if __name__ == "__main__":
    unittest.main()
