"""Atomic output: write to a temporary path beside the target, then rename.

A failed or interrupted command leaves either the old output or none, never half of it.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import errno
import os
import shutil
import tempfile
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from cua_bench.errors import CuaBenchError


def _umask_mode(mode: int) -> int:
    current = os.umask(0)
    os.umask(current)
    return mode & ~current


def check_output_dir(out: str | Path, *, overwrite: bool = False) -> None:
    """Refuse ``out`` as a new output directory: a file, or an existing directory
    without ``overwrite``. Commands call it before their work, so a taken ``--out``
    fails at once instead of after minutes of generating."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise CuaBenchError(f"{out} exists and is not a directory")
    if out.exists() and not overwrite:
        raise CuaBenchError(f"{out} already exists; pass --overwrite to replace it")


@contextmanager
def atomic_directory(out: str | Path, *, overwrite: bool = False) -> Iterator[Path]:
    """Yield a fresh temporary directory that replaces ``out`` when the block succeeds.

    The temporary is ``.<name>.<pid>.<random>.tmp`` beside ``out``; one a killed run
    left (its pid no longer alive) is removed by the next run for the same ``out``. With
    ``overwrite`` the old ``out`` is swapped for the new one in one step
    (renameat2(RENAME_EXCHANGE)), so a kill at any moment leaves the old or the new
    output, never none.
    """
    out = Path(out)
    check_output_dir(out, overwrite=overwrite)
    out.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(out)
    tmp = Path(
        tempfile.mkdtemp(prefix=f".{out.name}.{os.getpid()}.", suffix=".tmp", dir=out.parent)
    )
    try:
        yield tmp
        os.chmod(tmp, _umask_mode(0o777))
        if overwrite and out.exists():
            if rename_exchange(tmp, out):
                shutil.rmtree(tmp, ignore_errors=True)  # it holds the old output now
            else:
                old = out.parent / f".{out.name}.{os.getpid()}.{uuid.uuid4().hex[:8]}.tmp"
                out.rename(old)
                tmp.rename(out)
                shutil.rmtree(old, ignore_errors=True)
        elif not rename_noreplace(tmp, out):
            raise CuaBenchError(
                f"{out} appeared while this command ran (another run writing it?); "
                "left it as it is; pass --overwrite to replace it"
            )
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's live process
        return True
    return True


def remove_stale_temporaries(out: Path) -> list[Path]:
    """Remove the temporaries of ``out`` (``.<name>.<pid>.*.tmp``) whose process is gone;
    the ones removed. A live run's temporary is never touched."""
    removed = []
    prefix = f".{out.name}."
    try:
        siblings = list(out.parent.iterdir())
    except OSError:
        return removed
    for path in siblings:
        name = path.name
        if not (name.startswith(prefix) and name.endswith(".tmp")):
            continue
        pid_text = name[len(prefix) :].split(".", 1)[0]
        if not pid_text.isdigit() or _pid_alive(int(pid_text)):
            continue
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)
        removed.append(path)
    return removed


_RENAME_NOREPLACE = 1  # linux/fs.h
_RENAME_EXCHANGE = 2
_AT_FDCWD = -100


def rename_exchange(src: Path, dst: Path) -> bool:
    """Swap ``src`` and ``dst`` atomically (Linux renameat2(RENAME_EXCHANGE)); False
    where the system or filesystem lacks it (the caller falls back to two renames)."""
    libc = _libc()
    if libc is None or not hasattr(libc, "renameat2"):
        return False
    res = libc.renameat2(_AT_FDCWD, os.fsencode(src), _AT_FDCWD, os.fsencode(dst), _RENAME_EXCHANGE)
    if res == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.ENOSYS, errno.EINVAL):
        return False
    raise OSError(err, os.strerror(err), str(dst))


def rename_noreplace(src: Path, dst: Path) -> bool:
    """Rename ``src`` to ``dst`` unless ``dst`` exists, atomically; False if it exists.

    Uses Linux's renameat2(RENAME_NOREPLACE). Where that is missing, a plain rename is
    used after a check, which still never replaces a non-empty directory (rename(2)
    refuses that) but could replace an empty one created in between.
    """
    libc = _libc()
    if libc is not None and hasattr(libc, "renameat2"):
        res = libc.renameat2(
            _AT_FDCWD, os.fsencode(src), _AT_FDCWD, os.fsencode(dst), _RENAME_NOREPLACE
        )
        if res == 0:
            return True
        err = ctypes.get_errno()
        if err == errno.EEXIST:
            return False
        if err not in (errno.ENOSYS, errno.EINVAL):  # EINVAL: the filesystem lacks the flag
            raise OSError(err, os.strerror(err), str(dst))
    if dst.exists() or dst.is_symlink():
        return False
    try:
        os.rename(src, dst)
    except OSError as err:
        if err.errno in (errno.ENOTEMPTY, errno.EEXIST):
            return False
        raise
    return True


def _libc() -> ctypes.CDLL | None:
    try:
        return ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
    except OSError:
        return None


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file and a rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(tmp, _umask_mode(0o666))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_text(path: str | Path, text: str) -> None:
    atomic_write_bytes(path, text.encode("utf-8"))
