"""The tools' shared code: image metrics (imaging), how each engine is set up
for a comparison (render_setup), renders in separate Blender processes and
their cache (renders), and the comparison report (report).

The tools import it as `assm_tools`: their shell wrappers put tools/lib on
PYTHONPATH, and tools/blender links it into the scripts folder whose
`modules` Blender imports from."""
import os

TOOLS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ROOT = os.path.dirname(TOOLS)
