"""atheris (libFuzzer for Python) target for the campaign configuration loader.

The contract under test: any byte string either loads as a CampaignConfig or raises
CampaignConfigError (a ValueError naming the file, the key and the reason). Any other
exception, a hang or a crash is a bug. Run through `make fuzz` / `make fuzz-ci`.
"""

import sys

import atheris

with atheris.instrument_imports(include=["antisway"]):
    from antisway.experiments.campaign_config import CampaignConfigError, campaign_config_from_toml

SEED_DOCUMENT = b"""
name = "fuzz"
n = 20
seed = 3
controllers = ["asmc_tde", "tde_lqr"]
base = "scenario2"
nominal = "base"
[distributions]
m2 = {uniform = [2.0, 10.0]}
damping = {loguniform = [0.01, 0.25]}
noise_seed = {integers = [0, 4294967295]}
[targets]
transport_error_m = 0.04
"""


def test_one_input(data: bytes) -> None:
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return
    try:
        campaign_config_from_toml(text, source="<fuzz>")
    except CampaignConfigError:
        pass


def main() -> None:
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
