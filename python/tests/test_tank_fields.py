"""The tank's keywords are the one list of its settings (tank/tank_fields.hpp, etank.tank_fields()): every setting
is a keyword of EnergyTank, MultiPortTank and make, checked by the tank under its own name, read back under it,
and with the same defaults as the CLI's flags — a surface that misses a setting fails here."""
import math
import os
import subprocess

import pytest

import etank

FIELDS = etank.tank_fields()
KEYS = [field["key"] for field in FIELDS]

# A value the tank refuses for each kind of setting, alone (every default besides it).
REFUSED = {"number": math.nan, "optional number": math.nan, "choice": "sometimes"}
# A value of each setting away from its default, together valid (the exact rule lets e_max and the refill stop
# apply).
ACCEPTED = {"initial_energy_j": 5.0, "threshold_j": 0.5, "rule": "exact", "max_energy_j": 10.0,
            "smooth_band_j": 0.25, "smooth_profile": "linear", "power_limit_w": 7.0, "refill_stop_j": 8.0,
            "recharge_w": 3.0}


def test_the_list_names_every_setting_once_with_its_flag():
    assert len(set(KEYS)) == len(KEYS) > 0
    assert sorted(ACCEPTED) == sorted(KEYS), "give every setting a value of its own in ACCEPTED"
    for field in FIELDS:
        assert field["flag"].startswith("--tank-") and field["help"]
        assert field["kind"] in REFUSED
        assert ACCEPTED[field["key"]] != field["default"]


@pytest.mark.parametrize("field", FIELDS, ids=KEYS)
@pytest.mark.parametrize("surface", ["EnergyTank", "MultiPortTank", "make"])
def test_every_setting_is_a_keyword_the_tank_checks_under_its_name(surface, field):
    value = {field["key"]: REFUSED[field["kind"]]}
    build = {"EnergyTank": lambda: etank.EnergyTank(**value),
             "MultiPortTank": lambda: etank.MultiPortTank("all:1", **value),
             "make": lambda: etank.make("pendulum", **value)}[surface]
    with pytest.raises(ValueError, match=field["key"]) as error:
        build()
    assert "\n" not in str(error.value)


@pytest.mark.parametrize("tank", [lambda: etank.EnergyTank(tick_period_s=0.01, **ACCEPTED),
                                  lambda: etank.MultiPortTank("all:2", tick_period_s=0.01, **ACCEPTED)],
                         ids=["EnergyTank", "MultiPortTank"])
def test_every_setting_reads_back_under_its_keyword(tank):
    made = tank()
    for key, value in ACCEPTED.items():
        assert getattr(made, key) == value, key
    default = etank.EnergyTank()
    for field in FIELDS:
        assert getattr(default, field["key"]) == field["default"], field["key"]


def test_an_unknown_keyword_lists_the_settings():
    with pytest.raises(TypeError, match="initial_energy_j"):
        etank.EnergyTank(initial_energy=3.0)


def test_the_one_default_of_e0_is_the_clis_and_the_tanks():
    default = {field["key"]: field["default"] for field in FIELDS}["initial_energy_j"]
    assert default == 1e12  # tank/energy_tank.hpp says why: a gate acts only on a budget given on purpose
    assert etank.EnergyTank().initial_energy_j == default
    assert etank.MultiPortTank("all:1").initial_energy_j == default
    binary = os.environ["ETANK_BINARY"]  # set by CTest: the etank CLI of this build
    help_text = subprocess.run([binary, "evaluate", "--help"], check=True, capture_output=True, text=True).stdout
    assert "--tank-init FLOAT=1e+12" in help_text
    for field in FIELDS:
        assert field["flag"] + " " in help_text, field["flag"]
