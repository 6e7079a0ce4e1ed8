"""A ctypes binding of the libfm calls the benchmarks need (benchmark-only:
the library has its own C, command-line and Octave interfaces)."""
import ctypes as C

import numpy as np

_vp, _dp = C.c_void_p, C.POINTER(C.c_double)


def _ptr(a):
    return a.ctypes.data_as(_dp)


class Libfm:
    def __init__(self, path):
        lib = C.CDLL(path)
        lib.fm_synth_new.restype = _vp
        lib.fm_synth_free.argtypes = [_vp]
        lib.fm_estimator_new.restype = _vp
        lib.fm_estimator_free.argtypes = [_vp]
        lib.fm_synth_set_string.argtypes = [_vp, C.c_char_p, C.c_char_p]
        lib.fm_estimator_set_string.argtypes = [_vp, C.c_char_p, C.c_char_p]
        lib.fm_synth_generate.argtypes = [_vp, _dp, _dp, C.c_void_p, C.c_void_p, _dp]
        lib.fm_estimate.argtypes = [_vp, C.c_size_t, _dp, _dp, C.POINTER(_vp)]
        lib.fm_result_get_F.argtypes = [_vp, _dp]
        lib.fm_result_free.argtypes = [_vp]
        lib.fm_result_iterations.argtypes = [_vp]
        lib.fm_version_string.restype = C.c_char_p
        self.lib = lib

    def version(self):
        return self.lib.fm_version_string().decode()

    def scene(self, **options):
        """(x1, x2, F): n x 2 matches and the true F of libfm's generator."""
        s = self.lib.fm_synth_new()
        for k, v in options.items():
            status = self.lib.fm_synth_set_string(s, k.replace("_", "-").encode(),
                                                  str(v).encode())
            assert status == 0, (k, v)
        n = int(options.get("n", 100))
        x1, x2, F = np.zeros((n, 2)), np.zeros((n, 2)), np.zeros(9)
        assert self.lib.fm_synth_generate(s, _ptr(x1), _ptr(x2), None, None, _ptr(F)) == 0
        self.lib.fm_synth_free(s)
        return x1, x2, F.reshape(3, 3)

    def estimator(self, **options):
        """A callable (x1, x2) -> F or None, with the options set."""
        e = self.lib.fm_estimator_new()
        for k, v in options.items():
            status = self.lib.fm_estimator_set_string(e, k.replace("_", "-").encode(),
                                                      str(v).encode())
            assert status == 0, (k, v)
        lib = self.lib

        def run(x1, x2):
            x1 = np.ascontiguousarray(x1, dtype=float)
            x2 = np.ascontiguousarray(x2, dtype=float)
            r = _vp()
            if lib.fm_estimate(e, len(x1), _ptr(x1), _ptr(x2), C.byref(r)) != 0:
                return None
            F = np.zeros(9)
            lib.fm_result_get_F(r, _ptr(F))
            lib.fm_result_free(r)
            return F.reshape(3, 3)
        return run
