"""`--set <ref>=FILE` followed by `--set <ref>.set.<key>=v`: the edit applies to the new file.

Reference: the override contract (one field changes, its siblings are kept, in the order given).
Before the fix the whole-reference override was applied after the ``set`` edits and silently
dropped them."""

from pathlib import Path

from corrugation.io.schema_scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]


def test_set_after_a_new_reference_edits_the_new_file():
    sc = load_scenario(
        ROOT / "scenarios/bogie_tangent.yaml",
        ["vehicle=../configs/vehicles/bogie_trailer_passenger.yaml", "vehicle.set.carbody_load_n=1000"],
    )
    assert sc.schema.vehicle.path.endswith("bogie_trailer_passenger.yaml")
    assert sc.schema.vehicle.set == {"carbody_load_n": 1000}


def test_a_new_path_keeps_the_edits_of_the_reference():
    sc = load_scenario(
        ROOT / "scenarios/quickstart.yaml",
        ["wheelset.path=../configs/wheelsets/standard_passenger.yaml", "wheelset.set.modes.max_frequency_hz=900"],
    )
    assert sc.schema.wheelset.path.endswith("standard_passenger.yaml")
    assert sc.schema.wheelset.set["mesh.max_element_size_m"] == 0.03  # the scenario's own edit, kept
    assert sc.schema.wheelset.set["modes.max_frequency_hz"] == 900
