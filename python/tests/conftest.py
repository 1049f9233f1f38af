"""pytest setup: the package from this source tree, libfdc from $FDC_LIBRARY
(ctest sets it to the build tree's libfdc.so), diagrams relative to the
source tree (ctest runs there)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SOURCE, "python"))
if "FDC_LIBRARY" not in os.environ:
    guess = os.path.join(SOURCE, "build", "libfdc.so.0")
    if os.path.exists(guess):
        os.environ["FDC_LIBRARY"] = guess
os.environ.setdefault("FDC_LIB_PATH", os.path.join(SOURCE, "lib"))
