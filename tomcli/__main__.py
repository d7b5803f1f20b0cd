from tomcli.interfaces.cli import main

main()
