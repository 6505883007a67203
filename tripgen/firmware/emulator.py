"""Run a firmware image under qemu-system-arm with nothing of the host in its reach.

tripgen's budget and firmware-test images are built from folders that may come from elsewhere,
and qemu is not a sandbox: with ARM semihosting on, an image can run host commands (SYS_SYSTEM)
and open host files (SYS_OPEN). So these images run with semihosting off (qemu's default), no
network, no monitor, and qemu's own seccomp sandbox denying it new processes; they print over the
board's UART, which qemu connects to a pipe here and to nothing else, and end with the line
``"\\x04EXIT <status>"`` (templates/firmware/semihost.c, built with the target's ``uart``
define), at which this module ends qemu. An image that tries semihosting takes a fault instead.
"""
import os
import re
import selectors
import subprocess
import time

EXIT_LINE = re.compile(rb"\x04EXIT (-?\d+)\n")
# qemu's seccomp filter: no new processes, no privileges, no obsolete or resource calls
SANDBOX = "on,obsolete=deny,elevateprivileges=deny,spawn=deny,resourcecontrol=deny"


class EmulatorError(RuntimeError):
    """qemu could not run the image to its end."""


def uart_define(target):
    """The compiler define that sends an image's text to ``target``'s UART."""
    return f"-D{target.uart}"


def command(target, elf, icount=False):
    """The qemu command line that runs ``elf`` on ``target``'s board, sandboxed."""
    return ["qemu-system-arm", "-M", target.machine, *(["-icount", "shift=0"] if icount else []),
            "-nodefaults", "-display", "none", "-nic", "none", "-serial", "stdio",
            "-sandbox", SANDBOX, "-kernel", elf]


def run_image(target, elf, icount=False, timeout=300.0):
    """``(status, text)``: the image's exit status and what it printed (without its exit line);
    EmulatorError where qemu fails, the image ends without its exit line, or ``timeout``
    seconds pass."""
    process = subprocess.Popen(command(target, elf, icount), stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    output, errors = bytearray(), bytearray()
    deadline = time.monotonic() + timeout
    selector = selectors.DefaultSelector()
    selector.register(process.stdout, selectors.EVENT_READ, output)
    selector.register(process.stderr, selectors.EVENT_READ, errors)
    try:
        while selector.get_map():
            left = deadline - time.monotonic()
            if left <= 0:
                raise EmulatorError(f"{elf}: did not finish on qemu {target.machine} within "
                                    f"{timeout:g} s")
            for key, _ in selector.select(min(left, 1.0)):
                chunk = os.read(key.fileobj.fileno(), 65536)
                if not chunk:
                    selector.unregister(key.fileobj)
                    continue
                key.data.extend(chunk)
            found = EXIT_LINE.search(output)
            if found:
                text = output[:found.start()].decode("utf-8", "replace")
                return int(found.group(1)), text
        process.wait(timeout=max(deadline - time.monotonic(), 1.0))
        detail = errors.decode("utf-8", "replace").strip().splitlines()
        raise EmulatorError(f"{elf}: qemu {target.machine} ended (exit {process.returncode}) "
                            f"before the image's exit line: "
                            f"{detail[-1] if detail else 'no message'}\n"
                            f"{output.decode('utf-8', 'replace')[-3000:]}")
    finally:
        selector.close()
        if process.poll() is None:
            process.kill()
            process.wait()
        process.stdout.close()
        process.stderr.close()
