"""benchmarks/soak_launch.py's samples, the flatness rule applied to them
(stated in soak_launch.py's docstring), and the table it prints."""

from __future__ import annotations

import statistics
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from benchmarks.soak_probe import Images, SoakProcess

RSS_GROWTH = 0.10  # last quarter's mean over the first quarter's, at most
SHM_BYTES_GROWTH = 0.10
FDS_GROWTH = 4
THREADS_GROWTH = 2


@dataclass(frozen=True)
class Sample:
    at: float  # seconds since the launch started
    tree: frozenset[tuple[int, int]]  # (pid, start time) of the launch's tree
    rss_kib: int
    fds: int
    threads: int
    other_rss_kib: int  # the soak's processes outside the tree (the graph daemon)
    others: int
    shm_files: int
    shm_bytes: int
    shm_names: frozenset[tuple[str, int]]  # the files, as (name, inode)
    images: int


@dataclass
class Verdict:
    flat: list[str] = field(default_factory=list)  # the rules broken
    left: list[str] = field(default_factory=list)  # what outlived the stop
    stop_seconds: float | None = None
    images: Images | None = None
    rows: list[tuple[str, float, float, float, float, float, str, bool]] = field(
        default_factory=list
    )

    @property
    def ok(self) -> bool:
        return not self.flat and not self.left


def _quarters(samples: Sequence[Sample]) -> tuple[list[Sample], list[Sample]]:
    start, end = samples[0].at, samples[-1].at
    quarter = (end - start) / 4
    first = [s for s in samples if s.at <= start + quarter] or [samples[0]]
    last = [s for s in samples if s.at >= end - quarter] or [samples[-1]]
    return first, last


def _row(verdict: Verdict, name: str, samples: Sequence[Sample], value: Callable[[Sample], float],
         rule: str, holds: Callable[[float, float], bool]) -> None:  # fmt: skip
    first, last = _quarters(samples)
    q1 = statistics.fmean(value(s) for s in first)
    q4 = statistics.fmean(value(s) for s in last)
    values = [value(s) for s in samples]
    ok = holds(q1, q4)
    verdict.rows.append((name, values[0], values[-1], max(values), q1, q4, rule, ok))
    if not ok:
        verdict.flat.append(f"{name}: first quarter {q1:g}, last {q4:g} ({rule})")


def judge(
    samples: Sequence[Sample], images: Images, stop_seconds: float | None,
    left_after_launch: Sequence[SoakProcess], left: Sequence[int], shm_left: Sequence[str],
    daemon_stop: float | None, returncode: int | None,
) -> Verdict:  # fmt: skip
    verdict = Verdict(stop_seconds=stop_seconds, images=images)
    mib = 1 / 1024
    _row(verdict, "tree RSS (MiB)", samples, lambda s: s.rss_kib * mib,
         f"Q4 <= Q1 + {RSS_GROWTH:.0%}", lambda q1, q4: q4 <= q1 * (1 + RSS_GROWTH))
    _row(verdict, "tree open fds", samples, lambda s: s.fds,
         f"Q4 <= Q1 + {FDS_GROWTH}", lambda q1, q4: q4 <= q1 + FDS_GROWTH)
    _row(verdict, "tree threads", samples, lambda s: s.threads,
         f"Q4 <= Q1 + {THREADS_GROWTH}", lambda q1, q4: q4 <= q1 + THREADS_GROWTH)
    _row(verdict, "tree processes", samples, lambda s: len(s.tree),
         "the same ones throughout", lambda q1, q4: len({s.tree for s in samples}) == 1)
    _row(verdict, "daemon RSS (MiB)", samples, lambda s: s.other_rss_kib * mib,
         f"Q4 <= Q1 + {RSS_GROWTH:.0%}", lambda q1, q4: q4 <= q1 * (1 + RSS_GROWTH))
    first_files = samples[0].shm_files
    _row(verdict, "Fast DDS files in /dev/shm", samples, lambda s: s.shm_files,
         "never more than at the first sample",
         lambda q1, q4: max(s.shm_files for s in samples) <= first_files)
    _row(verdict, "their RAM (MiB)", samples, lambda s: s.shm_bytes / 2**20,
         f"Q4 <= Q1 + {SHM_BYTES_GROWTH:.0%}", lambda q1, q4: q4 <= q1 * (1 + SHM_BYTES_GROWTH))
    first_q, last_q = _quarters(samples)
    _row(verdict, "images saved", samples, lambda s: s.images, "more in Q4 than at its start",
         lambda q1, q4: samples[-1].images > last_q[0].images)
    if images.invalid:
        verdict.flat.append(f"{len(images.invalid)} images do not decode: {images.invalid[:5]}")
    if len(samples) < 4:
        verdict.flat.append(f"only {len(samples)} samples: too few to judge")
    if stop_seconds is None:
        verdict.left.append("the launch's tree still ran 30 s after SIGINT")
    if returncode != 0:
        verdict.left.append(f"the launch exited {returncode}, not 0")
    if left_after_launch:
        verdict.left.append("after the launch ended, still running: "
                            + ", ".join(f"{p.pid} {p.command[:60]}" for p in left_after_launch))
    if daemon_stop is None:
        verdict.left.append("the graph daemon still ran 10 s after `catkinpy daemon stop`")
    if left:
        verdict.left.append(f"processes of the soak left (killed now): {sorted(left)}")
    if shm_left:
        verdict.left.append(f"{len(shm_left)} Fast DDS files left in /dev/shm: {shm_left[:6]}")
    return verdict


def print_report(samples: Sequence[Sample], verdict: Verdict, first_image: float,
                 notes: str) -> None:  # fmt: skip
    span = samples[-1].at - samples[0].at
    print(f"\n{len(samples)} samples over {span / 60:.1f} min (first image saved "
          f"{first_image:.1f} s after the start; measured from {samples[0].at:.0f} s)")  # fmt: skip
    print(f"{'measure':28} {'first':>9} {'last':>9} {'max':>9} {'Q1 mean':>9} {'Q4 mean':>9}"
          f"  rule")  # fmt: skip
    for name, first, last, top, q1, q4, rule, ok in verdict.rows:
        print(f"{name:28} {first:9.1f} {last:9.1f} {top:9.1f} {q1:9.1f} {q4:9.1f}"
              f"  {rule}{'' if ok else '  <- BROKEN'}")  # fmt: skip
    images = verdict.images
    if images is not None:
        print(f"images: {images.count} saved, {images.count - len(images.invalid)} decode "
              f"(Pillow), {len(images.invalid)} do not")  # fmt: skip
    stop = "-" if verdict.stop_seconds is None else f"{verdict.stop_seconds:.2f} s"
    print(f"stop: SIGINT to every process of the tree gone in {stop}")
    print(notes)
    print("left: " + ("; ".join(verdict.left) if verdict.left else "nothing (processes, /dev/shm)"))
    print("verdict: " + ("flat" if not verdict.flat else "NOT flat: " + "; ".join(verdict.flat)))
