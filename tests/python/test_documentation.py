"""What an FMU carries about itself: its crate README rendered to HTML with the variable table and
the license in documentation/, the license texts, and the model description's author, copyright,
license and generation date; the repository's LICENSE files and CITATION.cff."""
import html.parser
import re
import xml.etree.ElementTree as ET
import zipfile

import pytest
import yaml

from conftest import ROOT, fmu_ids, fmu_path


def crate_of(fmu_id):
    for line in (ROOT / "fmus" / "fmus.txt").read_text().splitlines():
        parts = line.split()
        if parts and parts[0] == fmu_id:
            return parts[1]
    raise KeyError(fmu_id)


class Headings(html.parser.HTMLParser):
    """Collects the text of h1/h2 elements and the link targets."""

    def __init__(self):
        super().__init__()
        self.headings, self.links, self._in = [], [], None

    def handle_starttag(self, tag, attrs):
        if tag in ("h1", "h2"):
            self._in = tag
            self.headings.append("")
        if tag == "a":
            self.links.extend(v for k, v in attrs if k == "href")

    def handle_endtag(self, tag):
        if tag == self._in:
            self._in = None

    def handle_data(self, data):
        if self._in:
            self.headings[-1] += data


@pytest.mark.parametrize("fmu_id", fmu_ids())
def test_documentation_is_the_readme_with_variables_and_license(fmu_id):
    readme = (ROOT / crate_of(fmu_id) / "README.md").read_text()
    with zipfile.ZipFile(fmu_path(fmu_id)) as z:
        names = set(z.namelist())
        for lic in ("LICENSE-MIT.txt", "LICENSE-APACHE.txt"):
            assert f"documentation/{lic}" in names, names
        assert z.read("documentation/LICENSE-MIT.txt") == (ROOT / "LICENSE-MIT").read_bytes()
        assert z.read("documentation/LICENSE-APACHE.txt") == (ROOT / "LICENSE-APACHE").read_bytes()
        page = z.read("documentation/index.html").decode()
        md = ET.fromstring(z.read("modelDescription.xml"))
    p = Headings()
    p.feed(page)
    # Every Markdown heading of levels 1 and 2 of the README is a heading of the page.
    for h in re.findall(r"^#{1,2} (.+)$", readme, flags=re.M):
        text = re.sub(r"[`*]", "", re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", h)).strip()
        assert any(text in x for x in p.headings), (text, p.headings)
    assert f"{fmu_id} model variables" in p.headings
    # The variable table has a row for every variable of the description.
    for sv in md.iter("ScalarVariable"):
        assert f"<td>{sv.get('name')}</td>" in page, sv.get("name")
    assert "License" in p.headings
    assert {"LICENSE-MIT.txt", "LICENSE-APACHE.txt"} <= set(p.links)


@pytest.mark.parametrize("fmu_id", fmu_ids())
def test_model_description_names_author_license_and_date(fmu_id):
    with zipfile.ZipFile(fmu_path(fmu_id)) as z:
        md = ET.fromstring(z.read("modelDescription.xml"))
    assert md.get("author")
    assert "Copyright" in md.get("copyright", "")
    assert md.get("license", "").startswith("MIT OR Apache-2.0")
    # xs:dateTime in UTC, fixed per version.
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", md.get("generationDateAndTime", ""))
    assert md.get("generationDateAndTime") != "1970-01-01T00:00:00Z"


def test_repository_licenses_and_citation():
    assert "Apache License" in (ROOT / "LICENSE-APACHE").read_text()
    assert "MIT License" in (ROOT / "LICENSE-MIT").read_text()
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0"
    for key in ("message", "title", "authors", "version", "license"):
        assert cff.get(key), key
    paper = cff["preferred-citation"]
    assert paper["title"].startswith("Energy-Based Cooperative Control for Landing Fixed-Wing UAVs")
    assert [a["family-names"] for a in paper["authors"]][0] == "Muskardin"
    # The version cited is the crates' version.
    cargo = (ROOT / "Cargo.toml").read_text()
    assert f'version = "{cff["version"]}"' in cargo
