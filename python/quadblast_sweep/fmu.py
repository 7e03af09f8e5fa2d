"""Worker-side FMU cache.

* :class:`FmuRef` names an FMU by the SHA-256 of the file's bytes, with the path where
  the workers can read it (or none, when the client ships the bytes).
* :class:`ShipFmu` is a Dask worker plugin that carries the bytes to every worker once
  (also to workers that join or are restarted later: the scheduler keeps the plugin).
* :func:`extracted` unzips an FMU once per process, keyed by its hash.
* :func:`instance` gives the calling thread's :class:`Instance` (one fmpy FMU2Slave,
  instantiated once and reused across cases with fmi2Reset; re-instantiated after a
  call that failed).
"""

from __future__ import annotations

import atexit
import ctypes
import hashlib
import os
import shutil
import tempfile
import threading
from dataclasses import dataclass

__all__ = ["FmuRef", "ShipFmu", "Instance", "extracted", "instance", "file_sha256", "close_all"]

ERROR = 3


def file_sha256(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def collecting_callbacks(messages):
    """fmi2CallbackFunctions whose logger appends (status, category, message) to
    ``messages``; keep the returned object alive as long as the instance."""
    import fmpy
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)

    def log(env, inst, status, category, message):
        messages.append((int(status), (category or b"").decode(errors="replace"),
                         (message or b"").decode(errors="replace")))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(fmpy.free)
    try:  # fmpy's C proxy formats the message (vsnprintf) like a C host would
        from fmpy.logging import addLoggerProxy

        addLoggerProxy(ctypes.byref(cb))
    except Exception:
        pass
    return cb


@dataclass(frozen=True)
class FmuRef:
    """An FMU by content: ``sha256`` of the file, ``path`` readable by the workers (None:
    the bytes come with the :class:`ShipFmu` plugin)."""

    sha256: str
    path: str | None = None

    @classmethod
    def from_path(cls, path, ship: bool = False) -> "FmuRef":
        path = os.path.abspath(os.fspath(path))
        return cls(file_sha256(path), None if ship else path)


# sha256 -> bytes (from the ShipFmu plugin), sha256 -> (unzipdir, model description)
_SHIPPED: dict = {}
_EXTRACTED: dict = {}
_LOCK = threading.Lock()
_LOCAL = threading.local()
_ALL_INSTANCES: list = []
_TEMP_DIRS: list = []


try:
    from distributed.diagnostics.plugin import WorkerPlugin as _WorkerPlugin
except Exception:  # distributed not installed: serial use only
    _WorkerPlugin = object


class ShipFmu(_WorkerPlugin):
    """Dask worker plugin: keeps the FMU's bytes in
    the worker process so that :func:`extracted` can unzip them there. Register it with
    ``client.register_plugin(ShipFmu(data), name=...)``: the scheduler sends it to every
    worker, and again to each worker that joins later (a restarted one too)."""

    def __init__(self, data: bytes):
        self.data = data
        self.sha256 = hashlib.sha256(data).hexdigest()
        self.name = f"quadblast-fmu-{self.sha256[:16]}"

    def setup(self, worker=None):
        _SHIPPED[self.sha256] = self.data

    def teardown(self, worker=None):
        pass


def _cleanup():
    close_all()
    for d in _TEMP_DIRS:
        shutil.rmtree(d, ignore_errors=True)


atexit.register(_cleanup)


def extracted(ref: FmuRef):
    """(unzip directory, fmpy ModelDescription) of the FMU, unzipped once per process."""
    with _LOCK:
        hit = _EXTRACTED.get(ref.sha256)
        if hit is not None:
            return hit
        import fmpy

        try:  # on a Dask worker: in its local directory, which Dask cleans up
            from distributed import get_worker

            base = get_worker().local_directory
        except Exception:
            base = None
        d = tempfile.mkdtemp(prefix=f"quadblast-{ref.sha256[:12]}-", dir=base)
        _TEMP_DIRS.append(d)
        archive = os.path.join(d, "model.fmu")
        if ref.sha256 in _SHIPPED:
            with open(archive, "wb") as f:
                f.write(_SHIPPED[ref.sha256])
        elif ref.path is not None:
            try:
                shutil.copyfile(ref.path, archive)
            except OSError as e:
                raise RuntimeError(f"worker pid {os.getpid()}: cannot read the FMU {ref.path}: {e}"
                                   " (give ship_fmu=True / --ship-fmu to send it from the client)") from None
        else:
            raise RuntimeError(f"worker pid {os.getpid()}: the FMU {ref.sha256[:16]} was not shipped to this worker")
        got = file_sha256(archive)
        if got != ref.sha256:
            raise RuntimeError(f"worker pid {os.getpid()}: the FMU at {ref.path} is not the client's "
                               f"(sha256 {got[:16]}... here, {ref.sha256[:16]}... on the client)")
        unzipdir = os.path.join(d, "unzipped")
        fmpy.extract(archive, unzipdir=unzipdir)
        os.remove(archive)
        md = fmpy.read_model_description(os.path.join(unzipdir, "modelDescription.xml"))
        hit = (unzipdir, md)
        _EXTRACTED[ref.sha256] = hit
        return hit


class Instance:
    """One FMU2Slave with a logger that records the FMU's messages.

    Life cycle: :meth:`prepare` before each case (fmi2Reset of a used instance, or a new
    instance after a failed call), then the case's calls, then :meth:`done` or
    :meth:`failed`. ``messages`` holds (status, category, text) of the current case."""

    def __init__(self, ref: FmuRef):
        self.ref = ref
        self.unzipdir, self.md = extracted(ref)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.name: v for v in self.md.modelVariables}
        self.messages: list = []
        self.fmu = None
        self.used = False
        self.broken = True
        self.instantiations = 0
        self.resets = 0
        self.cases = 0

    def _new(self):
        from fmpy.fmi2 import FMU2Slave

        self._free()
        md = self.md
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.unzipdir,
                        modelIdentifier=md.coSimulation.modelIdentifier,
                        instanceName=f"quadblast_sweep_{os.getpid()}")
        cb = collecting_callbacks(self.messages)
        self._callbacks = cb  # kept alive as long as the instance
        fmu.instantiate(callbacks=cb, loggingOn=False)
        self.fmu = fmu
        self.used = False
        self.broken = False
        self.instantiations += 1

    def _free(self):
        if self.fmu is not None:
            try:
                self.fmu.freeInstance()  # also unloads the library (fmpy)
            except Exception:
                pass
            self.fmu = None

    def prepare(self):
        """Makes the instance ready for a new case (state Instantiated, messages cleared)."""
        self.messages.clear()
        if self.broken or self.fmu is None:
            self._new()
        elif self.used:
            try:
                self.fmu.reset()
                self.resets += 1
            except Exception:
                self._new()
        self.messages.clear()
        self.used = True
        self.cases += 1
        return self.fmu

    def failed(self):
        """After a failed FMI call: the next case gets a new instance."""
        self.broken = True

    def last_error(self) -> str:
        """The last message the FMU logged with status error or fatal ('' if none)."""
        for status, category, text in reversed(self.messages):
            if status >= ERROR:
                return text
        return ""

    def close(self):
        self._free()


def instance(ref: FmuRef) -> Instance:
    """The calling thread's instance of the FMU (one per worker thread; with Dask's
    ``threads_per_worker=1`` one per worker process)."""
    cache = getattr(_LOCAL, "instances", None)
    if cache is None:
        cache = _LOCAL.instances = {}
    inst = cache.get(ref.sha256)
    if inst is None:
        inst = cache[ref.sha256] = Instance(ref)
        with _LOCK:
            _ALL_INSTANCES.append(inst)
    return inst


def close_all():
    with _LOCK:
        for inst in _ALL_INSTANCES:
            inst.close()
        _ALL_INSTANCES.clear()
    if hasattr(_LOCAL, "instances"):
        _LOCAL.instances = {}
