"""fit: recovering a known Ward from its noise-free synthetic samples (to a relative 1e-3, the
recovery requirement of docs/fit.md), and what the FitResult carries."""

import numpy as np
import pytest

import photogonio as pg

WARD = {"model": "ward", "channels": ["r", "g", "b"], "params": {"kd": [0.35, 0.2, 0.08], "ks": [0.06, 0.05, 0.04], "alpha": 0.12}}


@pytest.fixture(scope="module")
def fitted():
    truth = pg.Model.from_json(WARD)
    table = pg.synthetic_samples(truth, pg.Setup.default([0.0, -10.0, -20.0, -30.0, -40.0, -50.0]), columns=8)
    return truth, table, pg.fit(table, "ward", cost="m2", optimizer="auto", seed=1)


def test_fit_recovers_a_simulated_ward(fitted):
    truth, _, result = fitted
    assert result.model.name == "ward"
    np.testing.assert_allclose(result.model.param_vector, truth.param_vector, rtol=1e-3)


def test_fit_result_carries_uncertainties_metrics_and_json(fitted):
    _, table, result = fitted
    labels = [p["label"] for p in result.parameters]
    assert labels == ["kd[r]", "kd[g]", "kd[b]", "ks[r]", "ks[g]", "ks[b]", "alpha"]
    assert set(result.uncertainties) == set(labels)
    assert all(u is not None and u >= 0.0 for u in result.uncertainties.values())
    assert result.metrics["test"] is None and isinstance(result.metrics["train"], dict)
    j = result.json
    assert j["model"]["model"] == "ward" and j["cost"]["name"] == "m2"
    assert j["cost"]["value"] == pytest.approx(result.cost)
    # The fitted model reproduces the table it was fitted to.
    l, v = table.directions()
    np.testing.assert_allclose(np.pi * result.model.eval(l, v), table.beta, rtol=1e-3)


def test_fit_is_reproducible_with_a_seed_and_takes_options(fitted):
    _, table, result = fitted
    again = pg.fit(table, pg.Model.from_json(WARD), optimizer="bobyqa", seed=1, fix={"alpha": 0.12})
    assert again.uncertainties["alpha"] is None
    assert again.model.param("alpha") == 0.12
    train = pg.fit(table, "lambert", train_lights=["L0", "L-10"], seed=1)
    assert train.metrics["test"] is not None
    assert train.json["train"]["lights"] == ["L0", "L-10"]


def test_fit_refuses_an_unknown_cost(fitted):
    _, table, _ = fitted
    with pytest.raises(pg.InputError, match="no-such-cost"):
        pg.fit(table, "ward", cost="no-such-cost")


def test_fit_releases_the_gil(fitted):
    # While a fit runs in another thread, this thread keeps running Python. With the GIL held
    # from the call to its end, no tick could be counted between `started` and `done`.
    import threading

    # The fit must outlast the wake-up of this thread (milliseconds on a loaded machine): the
    # global stage of `auto` on a few thousand samples takes a good fraction of a second.
    truth, _, _ = fitted
    table = pg.synthetic_samples(truth, pg.Setup.default([0.0, -10.0, -20.0, -30.0, -40.0, -50.0]), columns=400)
    started, done = threading.Event(), threading.Event()

    def work():
        started.set()
        pg.fit(table, "ward", optimizer="auto", seed=2)
        done.set()

    worker = threading.Thread(target=work)
    ticks = 0
    worker.start()
    started.wait()
    while not done.is_set():
        ticks += 1
    worker.join()
    assert ticks > 1000
