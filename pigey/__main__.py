from pigey.cli import main

raise SystemExit(main())
