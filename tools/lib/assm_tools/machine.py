"""How many of this machine's cores a benchmark gets right now: a virtual
machine's host can take a core away for minutes (a loop in two processes
then runs each at half speed), which no ratio of thread counts survives.
Benchmarks print it beside what they time, so that such rows can be read
for what they are."""
import multiprocessing
import time


def _spin(n):
    start = time.perf_counter()
    s = 0
    for i in range(n):
        s += i * i
    return time.perf_counter() - start


def cores_free(processes=2, n=3_000_000):
    """The effective parallelism of `processes` copies of a fixed CPU loop
    (processes x one copy's time alone / the slowest copy's time beside the
    others): about `processes` on an idle machine, 1 where they share one
    core. Takes about 0.2 s."""
    alone = min(_spin(n) for _ in range(2))
    with multiprocessing.get_context("fork").Pool(processes) as pool:
        together = max(pool.map(_spin, [n] * processes))
    return processes * alone / together
