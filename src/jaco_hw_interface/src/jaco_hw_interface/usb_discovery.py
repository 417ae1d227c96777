"""Find the Jaco on USB before loading Kinova's SDK, so a missing arm gets a one-line explanation."""
from typing import List

from jaco_hand_teleop.errors import HardwareError

KINOVA_VENDOR_ID = 0x22CD
UDEV_RULE = 'SUBSYSTEM=="usb", ATTR{idVendor}=="22cd", MODE="0666"'
UDEV_RULE_FILE = "src/jaco_hw_interface/udev/10-kinova-arm.rules"  # the rule, shipped, with how to install it


def find_kinova_devices() -> List[str]:
    """``bus:address`` of every USB device with Kinova's vendor id; HardwareError when USB cannot be scanned."""
    try:
        import usb.core
        devices = list(usb.core.find(find_all=True, idVendor=KINOVA_VENDOR_ID))
    except ImportError:
        raise HardwareError("pyusb is missing: install python3-usb (or set ~kinova/check_usb: false)") from None
    except Exception as exc:  # usb.core.NoBackendError and libusb errors
        raise HardwareError(f"cannot scan USB ({exc}): is libusb-1.0 installed?") from None
    return [f"{d.bus}:{d.address}" for d in devices]


def require_kinova_device() -> List[str]:
    """The Jaco's USB addresses; HardwareError with what to check when there is none."""
    found = find_kinova_devices()
    if not found:
        raise HardwareError(f"no Jaco on USB (vendor 0x{KINOVA_VENDOR_ID:04x}): check power and cable, and the udev "
                            f"rule {UDEV_RULE} (copy {UDEV_RULE_FILE} to /etc/udev/rules.d/)")
    return found
