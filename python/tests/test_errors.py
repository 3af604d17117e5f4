"""Errors: the library's InputError reaches Python as photogonio.InputError (a ValueError) with
its file/line/field message."""

import pytest

import photogonio as pg


def test_a_bad_sample_table_names_file_line_and_column(tmp_path):
    table = pg.synthetic_samples(pg.Model.from_json({"model": "lambert", "params": {"kd": 0.5}}), pg.Setup.default([0.0]), columns=5)
    path = tmp_path / "broken.csv"
    table.write(path)
    lines = path.read_text().splitlines()
    first = next(i for i, line in enumerate(lines) if not line.startswith("#"))  # the header
    header = lines[first].split(",")
    row = lines[first + 3].split(",")
    row[header.index("theta_i_deg")] = "not-a-number"
    lines[first + 3] = ",".join(row)
    path.write_text("\n".join(lines) + "\n")
    line_number = first + 4
    with pytest.raises(pg.InputError) as err:
        pg.SampleTable.read(path)
    assert isinstance(err.value, ValueError)
    message = str(err.value)
    assert "broken.csv" in message and f":{line_number}" in message and "theta_i_deg" in message


def test_a_missing_file_and_a_bad_model_field():
    with pytest.raises(pg.InputError, match="no-such-setup.toml"):
        pg.Setup.read("no-such-setup.toml")
    with pytest.raises(ValueError, match="alpha"):
        pg.Model.from_json({"model": "ggx", "params": {"alpha": -1.0}})
    with pytest.raises(pg.InputError, match="no-such-model"):
        pg.Model.from_json({"model": "no-such-model"})


def test_a_bad_model_file_is_named(tmp_path):
    path = tmp_path / "model.json"
    path.write_text('{"model": "ward", "params": {"kd": "red"}}')
    with pytest.raises(pg.InputError, match="model.json"):
        pg.Model.from_json(path)
