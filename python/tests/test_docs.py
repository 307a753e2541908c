"""docs/python.md's example runs as written (from a folder that holds the project's coefficients and trials)."""
import os
import pathlib
import re

from conftest import SOURCE_DIR


def test_the_example_of_docs_python_md_runs(tmp_path, monkeypatch):
    text = (SOURCE_DIR / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    example = next(b for b in blocks if b.startswith("import shipfit\n"))
    for folder in ("coefficients", "trials"):
        os.symlink(SOURCE_DIR / folder, tmp_path / folder)
    monkeypatch.chdir(tmp_path)
    scope = {}
    exec(compile(example, "docs/python.md", "exec"), scope)  # any exception fails the test
    assert pathlib.Path("mariner-edited.xml").exists()
    assert pathlib.Path("mariner-tuned.xml").exists()
    edited = pathlib.Path("mariner-edited.xml").read_text()
    assert 'value="-1160e-5"' in edited  # untouched coefficients keep their text
    assert scope["course"].characteristics["model_family"] == "abkowitz"


def test_a_value_set_in_python_is_stored_with_the_fewest_digits_that_read_back():
    import shipfit

    db = shipfit.Database.load(str(SOURCE_DIR / "coefficients" / "mariner.xml"))
    nr = db.ships[0].sets[0]["Nr"]
    for value in (1 / 3, -0.0467, -166e-5 * 1.1, 2.5e-7):
        nr.value = value
        assert nr.text == repr(value)
        assert float(nr.text) == value
