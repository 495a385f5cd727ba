"""Files a model names are read confined, bounded and never quoted (security issue,
"High: files outside the model are read and shown")."""

from __future__ import annotations

import os

import pytest

from acdef.io.untrusted import UnsafeFile, display, read_bytes, read_text


def test_regular_file_inside_is_read(tmp_path):
    (tmp_path / "t.csv").write_text("a,b\n1,2\n")
    assert read_text(tmp_path / "t.csv", inside=[tmp_path]) == "a,b\n1,2\n"


@pytest.mark.parametrize("target", ["/etc/passwd", "/proc/self/environ"])
def test_absolute_path_outside_is_refused_without_showing_contents(tmp_path, target):
    with pytest.raises(UnsafeFile) as exc:
        read_bytes(target, inside=[tmp_path])
    assert "leaves the model's folder" in str(exc.value) and "root:" not in str(exc.value)


def test_dotdot_and_symlink_escapes_are_refused(tmp_path):
    inner = tmp_path / "model"
    inner.mkdir()
    (tmp_path / "secret").write_text("s3cret")
    (inner / "link.csv").symlink_to(tmp_path / "secret")
    for p in (inner / ".." / "secret", inner / "link.csv"):
        with pytest.raises(UnsafeFile) as exc:
            read_bytes(p, inside=[inner])
        assert "s3cret" not in str(exc.value)


def test_fifo_device_directory_refused_before_opening(tmp_path):
    os.mkfifo(tmp_path / "fifo")
    for p, why in ((tmp_path / "fifo", "not a regular file"), ("/dev/zero", "not a regular file"),
                   (tmp_path, "is a directory")):
        with pytest.raises(UnsafeFile, match=why):
            read_bytes(p)  # returns at once: a FIFO is never opened, /dev/zero never read


def test_size_limit_is_checked_first(tmp_path):
    (tmp_path / "big").write_bytes(b"x" * 1000)
    with pytest.raises(UnsafeFile, match="over the limit"):
        read_bytes(tmp_path / "big", max_bytes=999)


def test_nul_in_path_and_bad_utf8(tmp_path):
    with pytest.raises(UnsafeFile, match="NUL"):
        read_bytes("a\x00b")
    (tmp_path / "latin1").write_bytes(b"caf\xe9")
    with pytest.raises(UnsafeFile, match="byte 3"):
        read_text(tmp_path / "latin1")


def test_display_escapes_terminal_controls():
    assert display("a\x1b[2Jb\nc") == "a\\x1b[2Jb\\nc"
    assert display("F-16 \u00e9") == "F-16 \u00e9"
