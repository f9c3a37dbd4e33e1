"""Bad input raises a Python exception naming the key or the file, as csm exits 2 naming it:
never a crash, and nothing of an existing run is overwritten."""
import numpy as np
import pytest

import csm
from conftest import SMOKE, small_scene


def test_scene_keys_read_as_a_dict():
    scene = csm.Scene.load(SMOKE, {"contact.normal_strength": 3.5, "grains.count": 30})
    assert scene["contact.normal_strength"] == 3.5 and scene["grains.count"] == 30
    assert scene["specimen"]["nx"] == 1 and scene.to_dict()["loading"]["test"] == "compression"
    assert scene["preparation.pressure"] == 7e6  # a default, filled in (σ0 = σ3)
    assert "dem.max_steps" in scene and "dem.nope" not in scene
    assert scene.overrides == {"contact.normal_strength": "3.5", "grains.count": "30"}
    again = scene.with_overrides({"grains.count": 40})
    assert again["grains.count"] == 40 and again["contact.normal_strength"] == 3.5
    assert csm.Scene.from_yaml(scene.to_yaml()).to_dict() == scene.to_dict()


@pytest.mark.parametrize("overrides, key, words", [
    ({"contact.frction": 0.4}, "contact.frction", "did you mean contact.friction"),
    ({"contact.friction": -1.0}, "contact.friction", "contact.friction"),
    ({"grains.count": "many"}, "grains.count", "grains.count"),
    ({"contact": 1}, "contact", "is a section"),
])
def test_a_bad_override_names_its_key(overrides, key, words):
    with pytest.raises(csm.SceneError, match=words) as error:
        csm.Scene.load(SMOKE, overrides)
    assert error.value.key == key and isinstance(error.value, ValueError)


def test_a_missing_scene_file_is_a_scene_error(tmp_path):
    with pytest.raises(csm.SceneError, match="nope.yaml"):
        csm.Scene.load(tmp_path / "nope.yaml")


def test_an_unknown_key_path_is_a_key_error():
    with pytest.raises(KeyError, match="did you mean contact.friction"):
        small_scene()["contact.frictio"]


def test_bad_ve_inputs(tmp_path):
    with pytest.raises(csm.InputError, match="nope.h5"):
        csm.VolumeElement.load(tmp_path / "nope.h5")
    (tmp_path / "text.h5").write_text("not HDF5")
    with pytest.raises(csm.InputError, match="text.h5"):
        csm.VolumeElement.load(tmp_path / "text.h5")
    ve = small_scene(**{"grains.count": 20}).prepare_ve()
    for F, words in ((np.eye(3), "2 x 2"), ([[np.nan, 0], [0, 1]], "finite"),
                     ([[0, 1], [1, 0]], "det F")):
        with pytest.raises(ValueError, match="F: .*" + words):
            ve.evaluate(F)
    with pytest.raises(ValueError, match="F12"):
        ve.drive({"F11": [1.0], "F22": [0.999]})
    with pytest.raises(ValueError, match="one of F11 and s11"):
        ve.drive({"X11": 1, "F12": 0, "F21": 0, "F22": 1})
    with pytest.raises(csm.InputError, match="path.csv"):
        (tmp_path / "path.csv").write_text("F11,F12\n1,0\n")
        ve.drive(tmp_path / "path.csv")


@pytest.mark.parametrize("ranks", [1, 2])
def test_a_run_refuses_a_folder_that_holds_a_run(tmp_path, ranks):
    (tmp_path / "curve.csv").write_text("a run's curve\n")
    with pytest.raises(csm.InputError, match="curve.csv exists already"):
        csm.run(small_scene(), out=tmp_path, ranks=ranks)
    assert (tmp_path / "curve.csv").read_text() == "a run's curve\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["curve.csv"]


def test_a_bad_cache_is_refused(tmp_path):
    scene = small_scene(**{"preparation.cache": str(tmp_path / "none.h5")})
    with pytest.raises(csm.InputError, match="preparation.cache"):
        csm.run(scene, out=tmp_path / "out")
    with pytest.raises(csm.InputError, match="none.h5"):
        scene.prepare_ve()
