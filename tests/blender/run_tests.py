"""Runs the Blender test suite with pytest inside Blender:

    tools/blender -b --factory-startup --python-exit-code 1 --python tests/blender/run_tests.py [-- PYTEST ARGS]
"""
import os
import sys

import pytest

here = os.path.dirname(os.path.abspath(__file__))
extra = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
code = pytest.main(["-q", "-p", "no:cacheprovider", "--rootdir", here, here] + extra)
sys.exit(int(code))
