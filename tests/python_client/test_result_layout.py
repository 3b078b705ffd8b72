"""The result file's names are written down twice, for the solver (solver/io/result_layout.hpp,
which its writer and reader use) and for Python (landslide_client.result_layout, which
read_result uses): the two must be the same table, name for name."""
import re

from daemons import SOURCE_DIR
from landslide_client import result_layout

HEADER = SOURCE_DIR / "solver" / "io" / "result_layout.hpp"


def cpp_layout():
    """{PYTHON_NAME: value} from the header's `inline constexpr char kCamelName[] = "value";`."""
    with open(HEADER, encoding="utf-8") as f:
        text = f.read()
    found = re.findall(r'inline constexpr char k(\w+)\[\] = "([^"]*)";', text)
    assert len(found) == text.count("inline constexpr"), "a constant the pattern does not read"
    return {re.sub(r"(?<!^)(?=[A-Z])", "_", name).upper(): value for name, value in found}


def python_layout():
    return {k: v for k, v in vars(result_layout).items() if k.isupper() and isinstance(v, str)}


def test_python_names_the_result_layout_as_the_solver_does():
    cpp, py = cpp_layout(), python_layout()
    assert len(cpp) > 40, HEADER
    assert sorted(set(cpp) - set(py)) == [], "in the header, not in result_layout.py"
    assert sorted(set(py) - set(cpp)) == [], "in result_layout.py, not in the header"
    assert {k: py[k] for k in cpp if py[k] != cpp[k]} == {}, "spelled differently in Python"
