"""``pigey certs``: a private CA and one certificate per service for the mutually authenticated fabric.

What it writes under ``OUT`` (default ``compose/certs``)::

    ca.pem  ca-key.pem                    the CA (keep ca-key.pem offline once the certificates exist)
    <name>/cert.pem  <name>/key.pem       one per name: router, the five services, operator
    <name>/zenoh.json5                    (services, operator) the client configuration: TLS to the router
                                          with this certificate (PIGEY_ZENOH_CONFIG points at it)

Each certificate's common name is the service's name: the router's access-control list
(``compose/zenoh-router.json5``) tells services apart by it, so a certificate grants exactly what the
ACL gives its name. Every certificate names ``--host`` values as subject alternative names (default:
``router``, ``localhost``, ``127.0.0.1``), which is what a client checks when it connects to the router.
``operator`` is for people and tools (``pigey health``, ``pigey run`` against the stack): it may call
everything, like the orchestrator; give it only to whoever may move the robot.

Keys are ECDSA P-256 (PKCS#8 PEM), made with the ``openssl`` command; nothing is downloaded. An
existing CA in ``OUT`` is reused (``--force`` makes a new one), so adding a service does not invalidate
the others.
"""

from __future__ import annotations

import dataclasses
import ipaddress
import json
import os
import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path

from pigey.errors import PigeyError

SERVICE_NAMES = ("robot_bridge", "perception", "tamp", "vla_server", "orchestrator")
NAMES = ("router", *SERVICE_NAMES, "operator")
DEFAULT_HOSTS = ("router", "localhost", "127.0.0.1")
DEFAULT_DAYS = 825
CONTAINER_DIR = "/certs"  # where compose mounts OUT in every container


class CertError(PigeyError):
    """Certificates could not be made (no openssl, a folder not writable, a bad host name)."""


@dataclasses.dataclass(frozen=True)
class Made:
    out: Path
    names: tuple[str, ...]
    new_ca: bool


def _openssl(*args: str, cwd: Path) -> None:
    exe = shutil.which("openssl")
    if exe is None:
        raise CertError("pigey certs needs the openssl command (Debian: apt-get install openssl)")
    proc = subprocess.run([exe, *args], cwd=cwd, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise CertError(f"openssl {args[0]} failed: {proc.stderr.strip()[-500:]}")


def _san(hosts: Sequence[str]) -> str:
    entries = []
    for host in dict.fromkeys(hosts):
        try:
            entries.append(f"IP:{ipaddress.ip_address(host)}")
        except ValueError:
            if not host or any(c.isspace() or c in ",/" for c in host):
                raise CertError(f"--host {host!r} is not a host name or an IP address") from None
            entries.append(f"DNS:{host}")
    return ",".join(entries)


def client_config(name: str, cert_dir: str, router: str = "tls/router:7447") -> dict:
    """The zenoh client configuration of ``name``: TLS to ``router`` with its own certificate."""
    return {
        "mode": "client",
        "connect": {"endpoints": [router]},
        "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
        "transport": {
            "link": {
                "tls": {
                    "root_ca_certificate": f"{cert_dir}/ca.pem",
                    "connect_private_key": f"{cert_dir}/{name}/key.pem",
                    "connect_certificate": f"{cert_dir}/{name}/cert.pem",
                    "enable_mtls": True,
                    "verify_name_on_connect": True,
                }
            }
        },
    }


def generate(
    out: str | Path,
    names: Sequence[str] = NAMES,
    *,
    hosts: Sequence[str] = DEFAULT_HOSTS,
    days: int = DEFAULT_DAYS,
    force: bool = False,
    config_dir: str = CONTAINER_DIR,
    router: str = "tls/router:7447",
) -> Made:
    """Write the CA (unless one exists and not ``force``) and a certificate per name; see the module docstring.

    ``config_dir`` is where the client configurations say the files are (compose mounts ``out`` there)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    new_ca = force or not (out / "ca.pem").exists() or not (out / "ca-key.pem").exists()
    if new_ca:
        _openssl("genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out", "ca-key.pem", cwd=out)
        _openssl(
            "req", "-x509", "-new", "-key", "ca-key.pem", "-sha256", "-days", str(days), "-subj", "/CN=pigey-ca",
            "-addext", "basicConstraints=critical,CA:TRUE", "-addext", "keyUsage=critical,keyCertSign,cRLSign",
            "-out", "ca.pem", cwd=out,
        )  # fmt: skip
    for name in names:
        folder = out / name
        folder.mkdir(exist_ok=True)
        with tempfile.TemporaryDirectory() as tmp:
            ext = Path(tmp) / "ext.cnf"
            ext.write_text(
                "basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyEncipherment\n"
                f"extendedKeyUsage=serverAuth,clientAuth\nsubjectAltName={_san(hosts)}\n"
            )
            csr = Path(tmp) / "req.csr"
            _openssl("genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out", f"{name}/key.pem",
                     cwd=out)  # fmt: skip
            _openssl("req", "-new", "-key", f"{name}/key.pem", "-subj", f"/CN={name}", "-out", str(csr), cwd=out)
            _openssl(
                "x509", "-req", "-in", str(csr), "-CA", "ca.pem", "-CAkey", "ca-key.pem", "-CAcreateserial",
                "-days", str(days), "-sha256", "-extfile", str(ext), "-out", f"{name}/cert.pem", cwd=out,
            )  # fmt: skip
        os.chmod(folder / "key.pem", 0o600)
        if name != "router":
            config = client_config(name, config_dir, router)
            (folder / "zenoh.json5").write_text(json.dumps(config, indent=2) + "\n", encoding="utf-8")
    os.chmod(out / "ca-key.pem", 0o600)
    return Made(out, tuple(names), new_ca)


def main(args) -> int:
    """The ``pigey certs`` command (arguments from :func:`add_arguments`)."""
    names = tuple(n.strip() for n in args.names.split(",") if n.strip()) if args.names else NAMES
    unknown = [n for n in names if n not in NAMES]
    if unknown:
        raise CertError(f"unknown names {unknown}; use some of {', '.join(NAMES)}")
    hosts = tuple(dict.fromkeys([*DEFAULT_HOSTS, *(args.host or ())]))
    made = generate(args.out, names, hosts=hosts, days=args.days, force=args.force, config_dir=args.config_dir)
    print(f"{'new' if made.new_ca else 'existing'} CA {made.out / 'ca.pem'}; certificates for {', '.join(names)}")
    print(f"hosts in every certificate: {', '.join(hosts)}; keep {made.out / 'ca-key.pem'} private")
    return 0


def add_arguments(parser) -> None:
    parser.add_argument("--out", default="compose/certs", help="folder to write [%(default)s]")
    parser.add_argument("--names", help=f"comma-separated subset of: {', '.join(NAMES)} [all]")
    parser.add_argument(
        "--host", action="append", metavar="HOST", help="another name or IP the router is reached by (repeatable)"
    )
    parser.add_argument("--days", type=int, default=DEFAULT_DAYS, help="validity [%(default)s]")
    parser.add_argument("--force", action="store_true", help="make a new CA even if OUT has one")
    parser.add_argument(
        "--config-dir",
        default=CONTAINER_DIR,
        help="where the zenoh.json5 files say the certificates are: compose mounts OUT at %(default)s; "
        "give OUT's absolute path for services run without containers",
    )
    parser.set_defaults(func=main)
