import sys
from pathlib import Path

# The tests import their shared mock slaves as a top-level module.
sys.path.insert(0, str(Path(__file__).parent))
