"""A mission run and its report (issue 7): scripts/run launches the default mission and
calls make.make_report on the run folder; each step of the report fails soft."""
