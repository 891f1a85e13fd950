"""The rules that decide when a fresh view of the graph is complete
(catkinpy/ros/graph/completeness.py), one case each."""

from __future__ import annotations

from catkinpy.ros.graph.completeness import Found, Verdict, judge

OWN, LAUNCH, PROBE = "own", "launch", "probe"  # participants, as their GUID prefixes


def found(writers: set[str], names: int, named: set[str], expected: int | None = 3) -> Found:
    return Found(writers=writers, readers=writers, expected=expected, localhost=True,
                 names=names, named=named)  # fmt: skip


def test_every_participant_named_is_complete() -> None:
    assert judge(found({OWN, LAUNCH, PROBE}, 4, {OWN, LAUNCH, PROBE})) == Verdict(True, False)


def test_two_nodes_of_one_participant_do_not_hide_another_s_missing_node() -> None:
    # own + launch's two nodes = 3 names for 3 participants, but the probe's
    # node has not arrived: the old count said complete.
    assert judge(found({OWN, LAUNCH, PROBE}, 3, {OWN, LAUNCH})) == Verdict(False, True)


def test_a_participant_not_found_yet_is_missing() -> None:
    assert judge(found({OWN, LAUNCH}, 2, {OWN, LAUNCH})) == Verdict(False, True)


def test_names_behind_the_participants_are_missing() -> None:
    assert judge(found({OWN, LAUNCH, PROBE}, 2, {OWN, LAUNCH, PROBE})) == Verdict(False, True)


def test_a_participant_whose_reader_is_unknown_is_not_complete_yet() -> None:
    early = Found(writers={OWN, LAUNCH}, readers={OWN}, expected=2, localhost=True, names=2,
                  named={OWN, LAUNCH})  # fmt: skip
    assert judge(early) == Verdict(False, False)


def test_without_a_port_count_the_names_decide() -> None:
    assert judge(found({OWN, LAUNCH}, 2, {OWN, LAUNCH}, expected=None)) == Verdict(True, False)
    assert judge(found({OWN, LAUNCH}, 2, {OWN}, expected=None)) == Verdict(False, True)


def test_more_participants_than_counted_on_localhost_waits() -> None:
    # One just ended and is still known: the count says nothing yet.
    assert judge(found({OWN, LAUNCH, PROBE}, 3, {OWN, LAUNCH, PROBE}, expected=2)).complete is False
