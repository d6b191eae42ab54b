"""The memory the recorder shares with the C CSV sink, so that payloads do not go through the pipe.

The recorder puts a frame's payload (rows of doubles, or CSV text it formatted itself) into a ring
of shared memory and sends only the frame's header through the pipe (see csv_sink.c: bit 62 of the
header, bit 61 when the payload starts at the ring's beginning). The sink appends each frame to the
CSV and then writes back how many ring bytes it is done with; the recorder overwrites no byte
before that, counts the frames the sink has finished, and knows the CSV is complete when the sink
has finished them all. A payload through the pipe is copied into the kernel and out again, on both
cores.
"""

from __future__ import annotations

import collections
import fcntl
import mmap
import os
import sys
import termios


class SinkRing:
    """A ring of ``size`` bytes in shared memory and the pipe of the sink's acknowledgements.

    Parameters
    ----------
    size : int
        Bytes of the ring (a multiple of 8); no payload may be larger.

    Raises
    ------
    OSError
        Shared memory cannot be made here (no ``memfd_create``: not Linux).
    """

    RING_FLAG = 1 << 62
    WRAP_FLAG = 1 << 61

    def __init__(self, size: int) -> None:
        if not hasattr(os, "memfd_create"):
            raise OSError("no memfd_create on this system")
        self.size = size
        self.fd = os.memfd_create("slfm-csv-ring")  # close-on-exec: only the sink gets it (pass_fds)
        self.ack_read = self.ack_write = -1
        try:
            os.ftruncate(self.fd, size)
            # the pages made at once, not one fault each while the loop runs
            self.map = mmap.mmap(self.fd, size, flags=mmap.MAP_SHARED | getattr(mmap, "MAP_POPULATE", 0))
            self.ack_read, self.ack_write = os.pipe()
        except OSError:
            self.close()
            raise
        self._made = 0  # ring bytes used since the start, the skipped ones included
        self._placed = 0  # where the payload :meth:`place` made room for starts, counted likewise
        self._done = 0  # of them, those the sink is done with
        self._frames = 0  # frames sent
        self._finished = 0  # of them, those the sink acknowledged
        self._acks = bytearray()
        self._waiting = bytearray(4)  # FIONREAD's answer
        self._rows: collections.deque[tuple[int, int]] = collections.deque()  # frames of rows: number, bytes
        self._rows_bytes = 0  # of those not finished

    def started(self) -> None:
        """The sink runs: close this process's copy of its end of the acknowledgements' pipe, so
        that a sink that ends is an end of file there."""
        os.close(self.ack_write)
        self.ack_write = -1

    def place(self, length: int) -> tuple[int, int]:
        """Where a payload of at most ``length`` bytes goes: its offset in the ring and the header's
        flags. Waits until the sink is done with those bytes.

        Raises
        ------
        OSError
            The sink ended (its acknowledgements' pipe closed).
        """
        if length > self.size:
            raise ValueError(f"a payload of {length} bytes in a ring of {self.size}")
        at = (self._made + 7) & ~7
        offset, flags = at % self.size, self.RING_FLAG
        if offset + length > self.size:
            at += self.size - offset
            offset, flags = 0, self.RING_FLAG | self.WRAP_FLAG
        while at + length - self._done > self.size:
            self._read_acks(wait=True)
        self._placed = at
        return offset, flags

    def put(self, flags: int, length: int, rows: bool) -> int:
        """Count a payload of ``length`` bytes written where :meth:`place` said, with its flags;
        returns its frame's header."""
        self._made = self._placed + length
        self.piped(length, rows)
        return length | flags

    def piped(self, length: int, rows: bool) -> None:
        """Count a frame whose payload of ``length`` bytes went through the pipe."""
        self._frames += 1
        if rows:
            self._rows.append((self._frames, length))
            self._rows_bytes += length

    def rows_unfinished(self) -> tuple[int, int]:
        """The frames of rows the sink has not finished (the one it formats included), and their bytes."""
        self._read_acks(wait=False)
        return len(self._rows), self._rows_bytes

    def wait_all(self) -> None:
        """Wait until the sink has written every frame sent.

        Raises
        ------
        OSError
            The sink ended first.
        """
        while self._finished < self._frames:
            self._read_acks(wait=True)

    def _read_acks(self, wait: bool) -> None:
        if not wait:
            fcntl.ioctl(self.ack_read, termios.FIONREAD, self._waiting)
            if int.from_bytes(self._waiting, sys.byteorder) < 8:
                return
        data = os.read(self.ack_read, 1 << 16)
        if not data:
            raise BrokenPipeError("the CSV sink ended")
        acks = self._acks
        acks += data
        whole = len(acks) - len(acks) % 8
        if not whole:
            return
        self._done = int.from_bytes(acks[whole - 8 : whole], "little")
        self._finished += whole // 8
        del acks[:whole]
        rows = self._rows
        while rows and rows[0][0] <= self._finished:
            self._rows_bytes -= rows.popleft()[1]

    def close(self) -> None:
        """Unmap the ring and close the descriptors."""
        if hasattr(self, "map"):
            try:
                self.map.close()
            except BufferError:  # a view of it outlived an interrupt: it is unmapped when collected
                pass
        for fd in (self.fd, self.ack_read, self.ack_write):
            if fd >= 0:
                os.close(fd)
        self.fd = self.ack_read = self.ack_write = -1
