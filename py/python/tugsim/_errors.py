"""The exceptions tugsim raises; their messages are those the ``tugsim`` command prints."""


class TugsimError(Exception):
    """A run or an analysis that failed (the simulation stopped, no escort equilibrium)."""


class ScenarioError(TugsimError, ValueError):
    """Bad input: a scenario, vessel or line file that cannot be read (every problem located
    ``file:line:column: field: ...``, one per line) or a value out of range."""
