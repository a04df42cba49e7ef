"""Sub-commands: each module defines ``register(subparsers)``; discovered by :mod:`actorsh.cli`."""
