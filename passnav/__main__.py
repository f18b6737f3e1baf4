from passnav.cli import main

main()
