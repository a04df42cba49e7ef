"""``python -m actorsh`` entry point."""

from actorsh.cli import main

raise SystemExit(main())
