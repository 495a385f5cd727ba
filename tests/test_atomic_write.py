"""Output files (security issue, "High: output paths"): atomic for regular files, in place for
devices and FIFOs, modes kept, write errors reported, nothing half-written."""

from __future__ import annotations

import os
import stat
import threading

import pytest

from acdef.io.atomic import atomic_write, atomic_write_all, check_output_path, same_file_twice


def test_new_file_gets_umask_permissions(tmp_path):
    p = tmp_path / "out.csv"
    atomic_write(p, b"a,b\n")
    assert p.read_bytes() == b"a,b\n"
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(p.stat().st_mode) == 0o666 & ~mask


def test_existing_file_keeps_its_mode(tmp_path):
    p = tmp_path / "secret.csv"
    p.write_bytes(b"old")
    p.chmod(0o600)
    atomic_write(p, b"new")
    assert p.read_bytes() == b"new" and stat.S_IMODE(p.stat().st_mode) == 0o600


def test_symlink_to_regular_file_stays_a_symlink(tmp_path):
    real = tmp_path / "real.csv"
    real.write_bytes(b"old")
    link = tmp_path / "link.csv"
    link.symlink_to(real)
    atomic_write(link, b"new")
    assert link.is_symlink() and real.read_bytes() == b"new"


def test_dev_null_is_written_in_place_not_replaced():
    before = os.stat("/dev/null")
    atomic_write("/dev/null", b"x" * 1000)
    after = os.stat("/dev/null")
    assert stat.S_ISCHR(after.st_mode) and after.st_rdev == before.st_rdev and after.st_ino == before.st_ino


def test_fifo_is_written_in_place(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got: list[bytes] = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_bytes()))
    reader.start()
    atomic_write(fifo, b"through the pipe")
    reader.join(5)
    assert got == [b"through the pipe"] and stat.S_ISFIFO(os.stat(fifo).st_mode)


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
def test_disk_full_is_reported():
    with pytest.raises(OSError) as exc:
        atomic_write("/dev/full", b"x" * 100)
    assert "/dev/full" in str(exc.value)


def test_directory_is_refused(tmp_path):
    with pytest.raises(IsADirectoryError):
        atomic_write(tmp_path, b"x")
    assert check_output_path(tmp_path) == "is a directory"


def test_up_front_checks(tmp_path):
    assert check_output_path(tmp_path / "new.csv") is None
    assert "does not exist" in (check_output_path(tmp_path / "missing" / "x.csv") or "")
    assert check_output_path("/dev/null") is None
    assert check_output_path("a\x00b") == "path contains a NUL byte"
    assert same_file_twice([tmp_path / "a", tmp_path / "b", tmp_path / "." / "a"]) == str(tmp_path / "." / "a")
    assert same_file_twice([tmp_path / "a", tmp_path / "b"]) is None


def test_no_temporary_left_when_rename_target_is_bad(tmp_path):
    d = tmp_path / "d"
    d.mkdir()
    with pytest.raises(OSError):
        atomic_write(d / "missing" / "x", b"x")
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["d"]


def test_pair_is_written_as_a_set_or_not_at_all(tmp_path):
    h, c = tmp_path / "m.h", tmp_path / "m.c"
    h.write_bytes(b"old h")
    atomic_write_all({h: b"new h", c: b"new c"})
    assert h.read_bytes() == b"new h" and c.read_bytes() == b"new c"
    bad = tmp_path / "sub"
    bad.mkdir()
    with pytest.raises(OSError):
        atomic_write_all({h: b"newer h", bad: b"x"})  # the second target is a directory
    assert h.read_bytes() == b"new h"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.c", "m.h", "sub"]
