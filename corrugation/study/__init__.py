"""The study layer: scenarios turned into models, runs, batches and regression reports.

It sits between ``corrugation.io`` (validated files) and the physics packages, which never
import it.

===================  ==========================================================
``scenario``         validated scenario → models (``ScenarioModels``), coupled system,
                     initial roughness
``consist``          bogies and trains: their track windows, statics, merged results
``single_pass``      the one way to run a pass and save/record it (``corrugation pass``,
                     the growth study's pass_first/ and pass_last/)
``growth_run``       growth study: passes → roughness updates → checkpoints, resume
``growth_outputs``   its result files and typed results (``GrowthHistory``,
                     ``GrowthSummary`` with the run's status)
``growth_rate_run``  linearised growth-rate spectrum (``corrugation growth-rate``)
``batch``            many scenarios in parallel (process pool or Dask), one table
``regress``          nightly regression: every scenario against stored baselines
``sweep``            parameter sweeps: Cartesian product of --grid axes as a batch,
                     one labelled results table (CSV, Parquet)
``sweep_plots``      dominant frequency and wavelength against each swept parameter
``wheelset_import``  imported 3-D mesh + modes file (io schema) → EulerianWheelset
===================  ==========================================================
"""
