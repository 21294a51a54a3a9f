"""Exceptions for user mistakes: the CLI prints them without a traceback."""


class SeakeepError(Exception):
    """A user-facing error (bad input, bad file, bad call); the message says what and why."""


class HullFileError(SeakeepError):
    """A hull file that cannot be read or fails validation; names the key and the reason."""
