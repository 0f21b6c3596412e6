"""`python -m voiceplan.bench [name ...]` (`make bench`): voiceplan.bench.run's command line."""
from voiceplan.bench.run import main

raise SystemExit(main())
