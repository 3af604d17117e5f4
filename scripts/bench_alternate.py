"""CPU-time comparisons of a photogonio benchmark with a Python (NumPy/SciPy) baseline, for the
scripts/bench-* comparison scripts.

Both sides are timed as process CPU time (Google Benchmark's MeasureProcessCPUTime, i.e.
getrusage; Python's time.process_time), one after the other in alternating rounds (ours, theirs,
ours, theirs, ...) so that a change of machine load hits both; the report gives the minimum
and the median of the rounds and the ratios min/min and median/median."""
import json
import os
import statistics
import subprocess
import time


def gbench_cpu_seconds(binary, name, env=None):
    """CPU seconds per iteration of the benchmark whose family name is `name` (a fresh process)."""
    regex = f'^{name}(/.*)?$'
    run_env = dict(os.environ)
    run_env.update(env or {})
    out = subprocess.run([binary, f'--benchmark_filter={regex}', '--benchmark_format=json'],
                         capture_output=True, text=True, check=True, env=run_env)
    runs = [b for b in json.loads(out.stdout)['benchmarks'] if b.get('run_type', 'iteration') == 'iteration']
    if len(runs) != 1:
        raise SystemExit(f'{binary}: {len(runs)} benchmarks match {regex}')
    unit = {'ns': 1e-9, 'us': 1e-6, 'ms': 1e-3, 's': 1.0}[runs[0]['time_unit']]
    return runs[0]['cpu_time'] * unit, runs[0]


def python_cpu_seconds(fn, min_seconds=0.5, min_calls=1):
    """CPU seconds per call of fn(): after one warm-up call, calls repeated for min_seconds."""
    fn()
    calls = 0
    t0 = time.process_time()
    while True:
        fn()
        calls += 1
        elapsed = time.process_time() - t0
        if elapsed >= min_seconds and calls >= min_calls:
            return elapsed / calls


def alternate(rounds, *measures):
    """rounds × (each of measures() in turn), each returning seconds; one list per measure."""
    results = [[] for _ in measures]
    for _ in range(rounds):
        for out, measure in zip(results, measures):
            out.append(measure())
    return results


def fmt(seconds):
    if seconds >= 1.0:
        return f'{seconds:.3f} s'
    if seconds >= 1e-3:
        return f'{seconds * 1e3:.3f} ms'
    if seconds >= 1e-6:
        return f'{seconds * 1e6:.1f} us'
    return f'{seconds * 1e9:.1f} ns'


def report(name, ours, theirs, theirs_name='numpy'):
    """One line: min and median of each side and the ratios theirs/ours."""
    omin, omed = min(ours), statistics.median(ours)
    tmin, tmed = min(theirs), statistics.median(theirs)
    print(f'{name:28s} photogonio min {fmt(omin):>10s} median {fmt(omed):>10s} | '
          f'{theirs_name} min {fmt(tmin):>10s} median {fmt(tmed):>10s} | '
          f'ratio min {tmin / omin:6.2f}x median {tmed / omed:6.2f}x  ({len(ours)} rounds, CPU time)',
          flush=True)
    return tmin / omin, tmed / omed
