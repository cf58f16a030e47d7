"""The applications of the library: what the paper claims and how this project checks it.

:mod:`~antisway.experiments.paper`
    Table 1, Tables 2-3 and the stated reductions, transcribed (data only).
:mod:`~antisway.experiments.claims`, :mod:`~antisway.experiments.targets`
    The claims of section 4 and the targets of the swing-damping controller, evaluated on runs.
:mod:`~antisway.experiments.report`
    ``metrics.json``, ``details.json`` and ``report.md`` rendered from what was evaluated.
:mod:`~antisway.experiments.reproduce`
    ``antisway run``: run the controllers, evaluate, write every file.
:mod:`~antisway.experiments.study`
    The ``smc_sac`` alias decision, the sweeps and the gain grid.
:mod:`~antisway.experiments.cycle_time`
    Every controller across control periods (section 5.1, ``antisway analyze cycle-time``).
:mod:`~antisway.experiments.tuning`
    Gain tuning by CMA-ES.
:mod:`~antisway.experiments.campaign_config`, :mod:`~antisway.experiments.campaign`,
:mod:`~antisway.experiments.campaign_report`
    Monte-Carlo robustness campaigns: the configuration file, the runs and the summary, the files.

These modules import the library (:mod:`antisway.scenario`, :mod:`antisway.simulation`, ...),
never :mod:`antisway.cli`; the library never imports them.
"""
