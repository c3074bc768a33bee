"""`python -m impulso` is the command line."""

from impulso.cli import main

main()
