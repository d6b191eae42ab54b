"""The transport under the hardware bridge: one datagram link to one peer.

The bridge's protocols (ours, docs/hil-protocol.md, and DCP 1.0) speak through :class:`UdpLink`: it
binds to loopback unless told otherwise, sends, receives without blocking (or with a timeout during a
handshake) and closes. Connecting the socket makes the kernel deliver datagrams from the peer's
address and port only, so a protocol never sees another sender's. A later transport (serial, CAN)
is another class with these five methods.
"""

from __future__ import annotations

import socket

from orchestrator.errors import shown


def parse_address(text: str) -> tuple[str, int]:
    """``host:port`` to a tuple; raises ValueError."""
    host, _, port = str(text).rpartition(":")
    if not host or not port.isdigit() or len(port) > 5 or not 0 <= int(port) < 65536:
        raise ValueError(f"expected HOST:PORT with a port from 0 to 65535, found {shown(text)}")
    return host, int(port)


def resolve_address(text: str, local: bool = False) -> tuple[str, int]:
    """``host:port`` resolved to an IPv4 address; ``local``: one this machine can bind to.

    Raises
    ------
    ValueError
        Not HOST:PORT, a host that does not resolve, or (``local``) an address not on this machine.
    """
    host, port = parse_address(text)
    try:
        address = str(socket.getaddrinfo(host, port, socket.AF_INET, socket.SOCK_DGRAM)[0][4][0])
    except (OSError, UnicodeError) as exc:
        raise ValueError(f"cannot resolve host {shown(host)}: {getattr(exc, 'strerror', None) or exc}") from None
    if local:
        probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            probe.bind((address, 0))
        except OSError as exc:
            raise ValueError(f"{host} ({address}) is not an address of this machine: {exc.strerror}") from None
        finally:
            probe.close()
    return address, port


class UdpLink:
    """A UDP/IPv4 socket bound to ``bind`` and connected to ``peer`` (both HOST:PORT).

    Raises
    ------
    ValueError, OSError
        An address that does not resolve, or a socket that cannot be opened.
    """

    def __init__(self, peer: str, bind: str = "127.0.0.1:0") -> None:
        self.peer = resolve_address(peer)
        local = resolve_address(bind, local=True)
        self._sock: socket.socket | None = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self._sock.bind(local)
            self._sock.connect(self.peer)  # the kernel then delivers datagrams from the peer's address only
        except OSError:
            self._sock.close()
            raise
        self._sock.setblocking(False)

    @property
    def local(self) -> tuple[str, int]:
        """The address and port this end sends from (and receives on)."""
        assert self._sock is not None
        return self._sock.getsockname()[:2]

    def send(self, data: bytes) -> bool:
        """Send one datagram; False if the peer's port is closed or the network refuses it."""
        if self._sock is None:
            return False
        try:
            self._sock.send(data)
            return True
        except OSError:  # ConnectionRefusedError (ICMP) included: the watchdog decides
            return False

    def receive(self, size: int) -> bytes | None:
        """The next waiting datagram (at most ``size`` bytes read), or None when none is waiting."""
        if self._sock is None:
            return None
        try:
            return self._sock.recv(size)
        except (BlockingIOError, InterruptedError, ConnectionRefusedError):
            return None

    def wait(self, size: int, timeout: float) -> bytes | None:
        """The next datagram within ``timeout`` seconds, or None."""
        if self._sock is None:
            return None
        self._sock.settimeout(max(timeout, 1e-4))
        try:
            return self._sock.recv(size)
        except (TimeoutError, ConnectionRefusedError, InterruptedError):
            return None
        finally:
            self._sock.setblocking(False)

    def close(self) -> None:
        """Close the socket (again: nothing)."""
        if self._sock is not None:
            self._sock.close()
            self._sock = None
