"""The repository stands on its own: nothing points outside it (a fresh clone elsewhere passes)."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCANNED = ("particula_mj", "assets", "tests", "docs", "notebooks", "benchmarks", "tools")
SUFFIXES = {".py", ".md", ".toml", ".txt", ".ipynb", ".sh", ".cfg", ".cff"}
# spelled in pieces so that this file does not match itself
FORBIDDEN = ("../" + "shared", "/work" + "/", "REFERENCE" + ".md", "DESIGN" + ".md", "GPU" + ".md")


def _text_files():
    yield from (ROOT / name for name in ("README.md", "pyproject.toml", "CHANGELOG.md", "CITATION.cff")
                if (ROOT / name).exists())
    for folder in SCANNED:
        for path in (ROOT / folder).rglob("*"):
            if path.suffix in SUFFIXES and ".venv" not in path.parts:
                yield path


def test_no_file_points_outside_the_repository():
    hits = [f"{p.relative_to(ROOT)}: {word}" for p in _text_files()
            for word in FORBIDDEN if word in p.read_text(errors="replace")]
    assert hits == []


def test_docs_link_only_to_files_that_exist():
    import re

    missing = []
    for doc in [ROOT / "README.md", *(ROOT / "docs").glob("*.md")]:
        for target in re.findall(r"\]\(([^)#\s]+)\)", doc.read_text()):
            if "://" not in target and not (doc.parent / target).exists():
                missing.append(f"{doc.relative_to(ROOT)} -> {target}")
    assert missing == []


def test_licence_and_citation_files():
    import tomllib

    import yaml

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    licence = (ROOT / "LICENSE").read_text()
    assert "Apache License" in licence and "Version 2.0, January 2004" in licence
    assert "END OF TERMS AND CONDITIONS" in licence and project["license"]["text"] == "Apache-2.0"
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0" and cff["license"] == "Apache-2.0"
    assert cff["version"] == project["version"]
    paper = cff["references"][0]
    assert paper["doi"] == "10.1190/geo2018-0481.1" and paper["journal"] == "Geophysics"
    assert [a["family-names"] for a in paper["authors"]] == ["Al Ibrahim", "Kerimov", "Mukerji", "Mavko"]
    assert "## Pack file schema" in (ROOT / "CHANGELOG.md").read_text()
