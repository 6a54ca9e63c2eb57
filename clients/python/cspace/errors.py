"""Exceptions: one class per problem+json ``type`` the server sends.

Every answer of status 400 or more is an RFC 9457 problem document
(``{"type": "/problems/<slug>", "title", "status", "detail", "errors",
"code"?}``); the client raises the class registered for its slug, so callers
can catch exactly what they handle::

    try:
        client.minkowski_2d(a, b)
    except cspace.InvalidGeometry as e:
        print(e.code, e.errors[0].pointer)   # self_intersection /a/outer/2
"""

from dataclasses import dataclass
from typing import Dict, List, Optional, Type


@dataclass(frozen=True)
class FieldError:
    """One entry of a problem's ``errors``: a JSON Pointer into the request
    (``/obstacles/0/outer/3``) and what is wrong there."""

    pointer: str
    message: str


class CspaceError(Exception):
    """Base of every error the client raises.

    ``status`` is the HTTP status (None when no answer arrived), ``type`` the
    problem type URI, ``code`` the machine-readable reason when the server
    gives one (``too_many_vertices``, ``self_intersection``, ...), ``errors``
    the field errors, ``retry_after`` the seconds of a ``Retry-After`` header.
    """

    slug = ""

    def __init__(self, detail: str, status: Optional[int] = None, type: str = "",
                 title: str = "", code: Optional[str] = None,
                 errors: Optional[List[FieldError]] = None,
                 retry_after: Optional[float] = None, body: Optional[dict] = None):
        super().__init__(detail)
        self.detail = detail
        self.status = status
        self.type = type
        self.title = title
        self.code = code
        self.errors = list(errors or [])
        self.retry_after = retry_after
        self.body = body or {}

    def __str__(self) -> str:
        head = f"{self.status} {self.title}" if self.status else self.title or "error"
        return f"{head}: {self.detail}" + (f" [{self.code}]" if self.code else "")


class TransportError(CspaceError):
    """No answer: the connection failed or timed out."""


class UnexpectedResponse(CspaceError):
    """An answer the client cannot read (not JSON where JSON was due)."""


_BY_SLUG: Dict[str, Type[CspaceError]] = {}


def _problem(slug: str, doc: str) -> Type[CspaceError]:
    name = "".join(part.capitalize() for part in slug.split("-"))
    cls = type(name, (CspaceError,), {"slug": slug, "__doc__": doc})
    _BY_SLUG[slug] = cls
    return cls


MalformedJson = _problem("malformed-json", "400: the body is not JSON (or nests too deeply).")
BadHeader = _problem("bad-header", "400: a header value holds a control character.")
BadQuery = _problem("bad-query", "400: a query parameter is malformed.")
BadBody = _problem("bad-body", "400: raw points whose length does not match their shape.")
BadRange = _problem("bad-range", "416: a malformed Range header.")
IncompleteBody = _problem("incomplete-body", "400: the body could not be read whole.")
HttpError = _problem("http-error", "A request httplib itself could not process.")
Unauthorized = _problem("unauthorized", "401: the route needs the bearer token.")
CrossOrigin = _problem("cross-origin", "403: a browser page of another origin sent it.")
NotFound = _problem("not-found", "404: no such route.")
SceneNotFound = _problem("scene-not-found", "404: no scene with that id.")
VersionConflict = _problem("version-conflict",
                           "409: the replace named a version the scene no longer has (another "
                           "write came first); read it again and retry.")
PreconditionFailed = _problem("precondition-failed",
                              "412: If-Match (if_version) did not name the scene's version, or "
                              "there is no scene.")
MethodNotAllowed = _problem("method-not-allowed",
                            "405: the method is not allowed here (also: a write to a store "
                            "served --read-only, code read_only).")
PayloadTooLarge = _problem("payload-too-large", "413: the body is over the server's limit.")
UnsupportedMediaType = _problem("unsupported-media-type",
                                "415: multipart bodies are refused, and raw points (octet-stream) "
                                "on a route that does not take them.")
InvalidRequest = _problem("invalid-request",
                          "422: the body does not match the schema (errors name the fields).")
InvalidGeometry = _problem("invalid-geometry",
                           "422: a polygon or polytope is not valid (code says how).")
InvalidGrid = _problem("invalid-grid", "422: an occupancy grid is not valid.")
LimitExceeded = _problem("limit-exceeded", "422: a size or work limit (code says which).")
Unsupported = _problem("unsupported", "422: the route does not support this input.")
Internal = _problem("internal", "500: a bug of the server's (logged there).")
Timeout = _problem("timeout", "503: the computation passed its timeout_ms.")
Overloaded = _problem("overloaded", "503: every slot is busy; retry after retry_after seconds.")
Storage = _problem("storage", "503: the scene store failed (disk full, I/O error).")
OutOfMemory = _problem("out-of-memory", "503: the request needed more memory than there is.")
# Sent by the load balancer of scripts/cluster.sh (HAProxy), not by a server.
NoReplica = _problem("no-replica", "503: no replica behind the load balancer answers.")
BadGateway = _problem("bad-gateway", "502: the replica serving the request went away.")
GatewayTimeout = _problem("gateway-timeout", "504: the replica did not answer in time.")

PROBLEM_CLASSES: Dict[str, Type[CspaceError]] = dict(_BY_SLUG)

__all__ = ["FieldError", "CspaceError", "TransportError", "UnexpectedResponse", "PROBLEM_CLASSES",
           "error_from_problem"] + [cls.__name__ for cls in _BY_SLUG.values()]


def error_from_problem(status: int, body: dict, retry_after: Optional[str] = None) -> CspaceError:
    """The exception for a problem document (its ``type`` picks the class;
    an unknown type gives a plain CspaceError)."""
    type_uri = str(body.get("type", ""))
    cls = _BY_SLUG.get(type_uri.rsplit("/", 1)[-1], CspaceError)
    errors = [FieldError(str(e.get("pointer", "")), str(e.get("message", "")))
              for e in body.get("errors", []) if isinstance(e, dict)]
    seconds = None
    if retry_after is not None:
        try:
            seconds = float(retry_after)
        except ValueError:
            seconds = None
    return cls(str(body.get("detail", "")), status=status, type=type_uri,
               title=str(body.get("title", "")), code=body.get("code"), errors=errors,
               retry_after=seconds, body=body)
