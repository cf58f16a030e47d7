"""atheris (libFuzzer for Python) target for the command line's argument parser.

Arguments are built from the fuzzer's bytes, mixing the verbs and options of ``antisway``
with arbitrary strings and numbers (0, -0.001, nan, inf, 1e308, ...). The contract under test:
parsing either gives a namespace or ends with argparse's exit (SystemExit: 2 for a bad
argument, 0 for --help and --version). Any other exception (a ValueError, ZeroDivisionError,
AssertionError from a type or range check) is a bug. Run through `make fuzz` / `make fuzz-ci`.
"""

import contextlib
import io
import sys

import atheris

with atheris.instrument_imports(include=["antisway", "argparse"]):
    import argparse  # noqa: F401 - instrumented with the package: the parser's paths are the coverage
    from antisway.cli import _build_parser

PARSER = _build_parser()  # built once: parse_args does not change it

TOKENS = [
    "run", "demo", "tune", "campaign", "analyze", "zero-dynamics", "closed-loop", "gain-grid", "alias", "sweep",
    "scenario1", "scenario2", "asmc_tde", "tde_lqr", "smc_sac", "--controllers", "--out", "--gains", "--dt",
    "--duration", "--n", "--workers", "--budget", "--sigma", "--popsize", "--seed", "--weights", "--force-limit",
    "--chattering-limit", "--resume", "--allow-failures", "--no-figures", "--quiet", "--help", "--version",
    "--scenario", "--params", "--l1n", "--values", "--scheduler", "0", "-0.001", "1e-9", "1e9", "nan", "inf",
    "-inf", "1e308", "-3", "100000000", "1,2", "0,0", "m2=6", "",
]


def test_one_input(data: bytes) -> None:
    fdp = atheris.FuzzedDataProvider(data)
    argv = []
    for _ in range(fdp.ConsumeIntInRange(0, 8)):
        if fdp.ConsumeBool():
            argv.append(TOKENS[fdp.ConsumeIntInRange(0, len(TOKENS) - 1)])
        else:
            argv.append(fdp.ConsumeUnicodeNoSurrogates(12))
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        try:
            PARSER.parse_args(argv)
        except SystemExit as exc:
            if exc.code not in (0, 2):
                raise


def main() -> None:
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()


if __name__ == "__main__":
    main()
