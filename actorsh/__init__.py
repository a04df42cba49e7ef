"""actorsh: a digital-actor shell that turns Japanese emotion words into walking motions."""

__version__ = "0.1.0"
