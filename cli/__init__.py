"""The `danli` command: argument parsing and printing over the library; no logic of its own."""
