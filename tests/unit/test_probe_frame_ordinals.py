"""The probe places a save logged by image_saver at the camera frame it
saved (tutorial_probe._ordinal): the frame's count when the probe counted
it, a lost frame as the next one counted, a frame from before its first
count left out (-1), a frame not counted yet waited for (None)."""

from __future__ import annotations

from collections import OrderedDict

from catkinpy.ros.tutorial_probe import _ordinal

COUNTED = OrderedDict([((10, 0), 1), ((10, 5), 2), ((10, 15), 3), ((10, 20), 4)])


def test_a_counted_frame_is_its_count() -> None:
    assert _ordinal(COUNTED, (10, 5)) == 2
    assert _ordinal(COUNTED, (10, 20)) == 4


def test_a_frame_the_probe_lost_counts_as_the_next_one_it_has() -> None:
    assert _ordinal(COUNTED, (10, 10)) == 3


def test_a_frame_from_before_the_first_count_is_left_out() -> None:
    assert _ordinal(COUNTED, (9, 999_999_995)) == -1


def test_a_frame_newer_than_the_last_count_is_waited_for() -> None:
    assert _ordinal(COUNTED, (10, 25)) is None
    assert _ordinal(OrderedDict(), (10, 0)) is None
