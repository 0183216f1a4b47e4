"""One exception class per kpmp_status; each carries the library's message."""


class KpmpError(Exception):
    """Base of every error libkpmp reports. `status` is the C status code."""

    status = None

    def __init__(self, message):
        super().__init__(message)
        self.message = message


class InvalidArgumentError(KpmpError):
    status = -1


class StructSizeError(KpmpError):
    status = -2


class KpmpIOError(KpmpError):
    status = -3


class ParseError(KpmpError):
    status = -4


class SceneError(KpmpError):
    status = -5


class OntologyError(KpmpError):
    status = -6


class KpmpIndexError(KpmpError, IndexError):
    status = -7


class PlannerError(KpmpError):
    status = -8


class KpmpMemoryError(KpmpError, MemoryError):
    status = -9


class InternalError(KpmpError):
    status = -10


_BY_STATUS = {cls.status: cls for cls in KpmpError.__subclasses__()}


def raise_for_status(status, message):
    cls = _BY_STATUS.get(status, KpmpError)
    err = cls(message)
    if cls is KpmpError:
        err.status = status
    raise err
