"""The harbour family from Python (docs/harbour.md): astern revolutions, the crash stop and its IMO check."""
import pytest

import shipfit
from conftest import KVLCC2, SOURCE_DIR

ESSO = str(SOURCE_DIR / "coefficients" / "esso-osaka.xml")


def test_crash_stop_of_the_esso_osaka_model():
    run = shipfit.simulate(ESSO, "stop:-8/5")
    c = run.characteristics
    assert c["model_family"] == "mmg-harbour"
    assert c["head_reach_m"] == pytest.approx(12.19, abs=0.01)
    assert c["track_reach_m"] > c["head_reach_m"]
    assert c["imo_stopping_pass"] is True


def test_astern_revolutions_are_taken_by_the_harbour_family_only():
    run = shipfit.simulate(ESSO, "turn:35", rpm=-8, duration=30)
    assert run.u[-1] < run.u[0]  # astern thrust decelerates
    with pytest.raises(shipfit.InputError, match="mmg-harbour"):
        shipfit.simulate(KVLCC2, "turn:35", rpm=-8, duration=30)
