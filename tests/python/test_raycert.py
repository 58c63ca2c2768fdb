"""The raycert Python module: trace and validate on NumPy arrays (docs/python.md).
Expectations come from the exact tier (trace with tier="exact"), never from the call under test."""
import os
import tempfile
import unittest

import numpy as np

import raycert

SCENE = """{"raycert_scene": 1, "objects": [
  {"id": "tri", "type": "triangle", "vertices": [[0.1, 0.2, 3.3], [2.7, 0.3, 3.1], [0.4, 2.9, 3.7]]},
  {"id": "ball", "type": "sphere", "center": [0.3, 0.1, -0.2], "radius": 0.7},
  {"id": "slab", "type": "box", "min": [-3, -3, 5], "max": [3, 3, 6]}
]}"""


class RaycertModule(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp()
        cls.path = os.path.join(cls.dir, "scene.json")
        with open(cls.path, "w") as f:
            f.write(SCENE)
        cls.scene = raycert.load_scene(cls.path)
        rng = np.random.default_rng(20261218)
        n = 3000
        cls.o = rng.uniform(-2, 2, (n, 3))
        cls.o[:, 2] = rng.uniform(-4, -2, n)
        target = rng.uniform(-1.5, 2.5, (n, 3))
        target[:, 2] = rng.uniform(-1, 6, n)
        cls.d = target - cls.o

    def test_scene(self):
        self.assertEqual(self.scene.ids, ["tri", "ball", "slab"])
        self.assertEqual(len(self.scene), 3)
        with self.assertRaises(ValueError) as e:
            raycert.load_scene(os.path.join(self.dir, "missing.json"))
        self.assertIn("missing.json", str(e.exception))

    def test_certified_equals_exact(self):
        c = raycert.trace(self.scene, self.o, self.d, tier="certified", outputs="t,point")
        e = raycert.trace(self.scene, self.o, self.d, tier="exact", outputs="t,point")
        self.assertTrue(np.array_equal(c["hit"], e["hit"]))
        self.assertTrue(np.array_equal(c["object"], e["object"]))
        self.assertTrue(np.array_equal(c["t"], e["t"], equal_nan=True))
        self.assertTrue(np.array_equal(c["point"], e["point"], equal_nan=True))
        self.assertGreater(c["hit"].sum(), 1000)
        self.assertGreater((~c["hit"]).sum(), 100)
        self.assertTrue(np.all(np.isnan(c["t"][~c["hit"]])))
        self.assertTrue(np.all(c["object"][~c["hit"]] == -1))

    def test_layouts_and_dtypes_give_the_same_answer(self):
        ref = raycert.trace(self.scene, self.o, self.d)
        fortran = raycert.trace(self.scene, np.asfortranarray(self.o), np.asfortranarray(self.d))
        self.assertTrue(np.array_equal(ref["t"], fortran["t"], equal_nan=True))
        o32, d32 = self.o.astype(np.float32), self.d.astype(np.float32)
        a = raycert.trace(self.scene, o32, d32)
        b = raycert.trace(self.scene, o32.astype(np.float64), d32.astype(np.float64))
        self.assertTrue(np.array_equal(a["t"], b["t"], equal_nan=True))
        tmax = np.full(len(self.o), np.inf)
        c = raycert.trace(self.scene, self.o, self.d, tmin=0.0, tmax=tmax)
        self.assertTrue(np.array_equal(ref["t"], c["t"], equal_nan=True))
        # a tmax below every hit leaves nothing
        none = raycert.trace(self.scene, self.o, self.d, tmax=1e-9)
        self.assertFalse(none["hit"].any())

    def test_bad_rays_are_errors_naming_the_row(self):
        o = self.o[:5].copy()
        o[3, 1] = np.nan
        with self.assertRaises(ValueError) as e:
            raycert.trace(self.scene, o, self.d[:5])
        self.assertIn("ray 3", str(e.exception))
        d = self.d[:5].copy()
        d[2] = 0
        with self.assertRaises(ValueError) as e:
            raycert.trace(self.scene, self.o[:5], d)
        self.assertIn("ray 2", str(e.exception))
        with self.assertRaises(ValueError):
            raycert.trace(self.scene, self.o[:5, :2], self.d[:5, :2])
        with self.assertRaises(ValueError):
            raycert.trace(self.scene, self.o[:5], self.d[:4])
        with self.assertRaises(ValueError):
            raycert.trace(self.scene, self.o[:5], self.d[:5], tier="approximate")

    def exact(self, **kw):
        return raycert.trace(self.scene, self.o, self.d, tier="exact", **kw)

    def test_validate_passes_exact_and_flags_injected_errors(self):
        e = self.exact(outputs="t,normal")
        v = raycert.validate(self.scene, self.o, self.d, e["hit"], e["t"], object=e["object"], normal=e["normal"])
        names = np.array(raycert.verdict_names)
        self.assertEqual(v["summary"]["disagreements"], 0, names[v["verdict"]][:20])
        self.assertEqual(v["summary"]["rays"], len(self.o))
        self.assertTrue(np.array_equal(v["exact_t"], e["t"], equal_nan=True))
        hits = np.flatnonzero(e["hit"])
        t = e["t"].copy()
        t[hits[:50]] *= 1 + 1e-9  # far off
        hit = e["hit"].copy()
        hit[hits[50:100]] = False  # dropped
        obj = e["object"].copy()
        obj[hits[100:150]] = (obj[hits[100:150]] + 1) % 3  # swapped
        normal = e["normal"].copy()
        normal[hits[150:200]] *= -1  # flipped
        v = raycert.validate(self.scene, self.o, self.d, hit, t, object=obj, normal=normal)
        got = names[v["verdict"]]
        self.assertTrue(np.all(got[hits[:50]] == "t_off"), got[hits[:50]])
        self.assertTrue(np.all(got[hits[50:100]] == "false_miss"))
        self.assertTrue(np.all(got[hits[100:150]] == "wrong_object"))
        self.assertTrue(np.all(got[hits[150:200]] == "normal_off"))
        self.assertEqual(v["summary"]["disagreements"], 200)
        self.assertEqual(raycert.validate(self.scene, self.o, self.d, hit, t, object=obj, normal=normal,
                                          normal_sign="any")["summary"]["normal_off"], 0)

    def test_validate_float32_against_the_inputs_as_seen(self):
        seen = raycert.load_scene(self.path, precision="float32")
        o32, d32 = self.o.astype(np.float32), self.d.astype(np.float32)
        e = raycert.trace(seen, o32, d32, tier="exact")
        t32 = e["t"].astype(np.float32)
        v = raycert.validate(self.scene, self.o, self.d, e["hit"], t32, precision="float32", tol_ulp=0)
        self.assertEqual(v["summary"]["disagreements"], 0)
        hits = np.flatnonzero(e["hit"])
        bumped = t32.copy()
        bumped[hits] = np.nextafter(bumped[hits], np.float32(np.inf))
        v = raycert.validate(self.scene, self.o, self.d, e["hit"], bumped, precision="float32", tol_ulp=0)
        self.assertTrue(np.all(v["t_ulp"][hits] == 1))
        with self.assertRaises(ValueError):
            raycert.validate(seen, self.o, self.d, e["hit"], t32, precision="float32", against="given")

    def test_validate_malformed_claims_keep_their_row(self):
        e = self.exact()
        t = e["t"].copy()
        hits = np.flatnonzero(e["hit"])
        t[hits[0]] = np.inf
        obj = e["object"].copy()
        obj[hits[1]] = 7
        v = raycert.validate(self.scene, self.o, self.d, e["hit"], t, object=obj)
        self.assertEqual(len(v["verdict"]), len(self.o))
        self.assertEqual(raycert.verdict_names[v["verdict"][hits[0]]], "malformed")
        self.assertEqual(raycert.verdict_names[v["verdict"][hits[1]]], "malformed")
        self.assertIn("not an object index", v["note"][hits[1]])


if __name__ == "__main__":
    unittest.main()
