"""The exceptions of rcac: the command line's error classes (exit status 2 and 4) as Python ones."""


class InputError(ValueError):
    """Bad input, naming the field: ``e.field`` (e.g. ``"u[1]"``, ``"duration_s"``) and ``e.reason``.

    ``str(e)`` is ``"<field>: <reason>"``, the line ``rcac`` prints after ``rcac: error:``.
    """

    def __init__(self, field, reason):
        super().__init__(f"{field}: {reason}")
        self.field = field
        self.reason = reason

    def __reduce__(self):  # picklable (multiprocessing) with both arguments
        return (type(self), (self.field, self.reason))


class VerifyError(InputError):
    """A golden directory that fails a check (a checksum, a manifest key, the CSV form): exit status 4
    of ``rcac golden verify``. ``e.field`` names the file."""
