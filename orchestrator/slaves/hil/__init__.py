"""The hardware-in-the-loop link: the UDP protocol, the bridge slave and the rig emulator."""
