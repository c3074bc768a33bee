from impulso.cli import main

main()
