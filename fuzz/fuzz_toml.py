"""atheris (libFuzzer for Python) target for the TOML scenario loader.

The contract under test: any byte string either loads as a valid Scenario or raises
ScenarioFileError (a ValueError naming the file, the key and the reason). Any other exception,
a hang or a crash is a bug. Run through `make fuzz` (FUZZ_SECONDS bounds it).
"""

import sys

import atheris

with atheris.instrument_imports(include=["antisway"]):
    from antisway.scenario_file import ScenarioFileError, scenario_from_toml

SEED_DOCUMENT = b"""
name = "fuzz"
duration = 5.0
[plant]
m2 = 6.0
[disturbance]
kind = "white_noise"
stddev = [8, 8, 0.4, 0.4, 0.4, 0.4]
[[reference.moves]]
at = 1.0
goal = [1.0, 2.0]
duration = [3.0, 4.0]
"""


def test_one_input(data: bytes) -> None:
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return
    try:
        scenario_from_toml(text, source="<fuzz>")
    except ScenarioFileError:
        pass


def main() -> None:
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
