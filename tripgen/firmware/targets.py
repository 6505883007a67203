"""The microcontrollers tripgen builds firmware for, and the qemu boards that run them."""
from dataclasses import dataclass
from typing import Tuple


@dataclass(frozen=True)
class Target:
    name: str
    description: str
    cpu: str
    flags: Tuple[str, ...]        # compiler and linker flags of the CPU and its floating point
    real: str                     # the default precision of the generated C
    fpu: bool
    machine: str = ""             # the qemu-system-arm board that runs the image ("" on the host)
    board: str = ""
    flash_origin: str = "0x00000000"
    flash_size: str = "4M"
    ram_origin: str = "0x20000000"
    ram_size: str = "128K"
    stack_size: str = "32K"
    # the define that sends an image's text to the board's UART (tripgen.firmware.emulator)
    uart: str = "FIRMWARE_UART_CMSDK=0x40004000UL"

    @property
    def cross(self):
        return bool(self.machine)


TARGETS = {
    "m4f": Target("m4f", "Cortex-M4F (single-precision FPU)", "Cortex-M4F",
                  ("-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"),
                  "float", True, "mps2-an386", "Arm MPS2+ AN386"),
    "m7": Target("m7", "Cortex-M7 (double-precision FPU)", "Cortex-M7",
                 ("-mcpu=cortex-m7", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv5-d16"),
                 "double", True, "mps2-an500", "Arm MPS2+ AN500"),
    # no FPU: float arithmetic in software; qemu has no M0+ board, and the BBC micro:bit's Cortex-M0
    # runs the same ARMv6-M code (its nRF51: 256 KiB flash, 16 KiB RAM)
    "m0plus": Target("m0plus", "Cortex-M0+ (no FPU, float in software)", "Cortex-M0+",
                     ("-mcpu=cortex-m0plus", "-mthumb", "-mfloat-abi=soft"),
                     "float", False, "microbit", "BBC micro:bit (Cortex-M0, ARMv6-M)",
                     flash_size="256K", ram_size="16K", stack_size="8K",
                     uart="FIRMWARE_UART_NRF51=0x40002000UL"),
    "host": Target("host", "host computer", "host", (), "double", True),
}
