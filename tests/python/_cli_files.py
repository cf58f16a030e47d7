"""Small files the CLI tests run: a one-second scenario and a three-scenario campaign."""

from __future__ import annotations

#: A campaign of three short Scenario 1 runs per controller (ASMC-TDE, TDE-LQR).
TINY_CAMPAIGN = """name = "tiny"
n = 3
seed = 5
controllers = ["asmc_tde", "tde_lqr"]
base = "scenario1"
duration = 1.0
[distributions]
m2 = {uniform = [4.0, 6.0]}
"""


def short_file(tmp_path, duration=1.0, name="short", extra=""):
    p = tmp_path / f"{name}.toml"
    p.write_text(f'base = "scenario1"\nname = "{name}"\nduration = {duration}\n{extra}')
    return str(p)
