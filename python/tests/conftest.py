import os
import pathlib
import shutil

import pytest

SOURCE = pathlib.Path(os.environ.get("BREPSCOPE_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
FIXTURES = SOURCE / "fixtures" / "step"


@pytest.fixture(scope="session")
def exe():
    path = os.environ.get("BREPSCOPE_EXE") or shutil.which("brepscope")
    if not path:
        pytest.fail("set BREPSCOPE_EXE to the brepscope program (CTest does)")
    return path


def fixture_files():
    return sorted(FIXTURES.glob("*.step"))
