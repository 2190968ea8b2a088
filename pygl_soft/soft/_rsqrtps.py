"""The x86 ``vrsqrtps`` approximation as measured on the reference machine (data only).

llvmpipe's linear-to-sRGB conversion (``lp_build_linear_to_srgb`` in
gallivm/lp_bld_format_srgb.c) calls ``lp_build_fast_rsqrt``, which emits the
bare ``rsqrtps`` instruction with no Newton step, so the 8-bit sRGB codes
llvmpipe writes depend on this instruction's exact output.

Measured on the Intel Xeon that runs the reference llvmpipe: the result for a
normal float ``x = 1.m * 2**e`` depends only on the parity of ``e`` and the top
10 bits of ``m`` (2,048 classes; checked over all 2**24 floats in [1, 4) and
10**6 random normal floats), and scales as ``rsqrt(4 x) = rsqrt(x) / 2``.
Every result for [1, 4) lies in [0.5, 1) with only its top 12 mantissa bits
set, so the table holds those 12 bits: entry ``(parity << 10) | (m >> 13)``
gives ``0x3F000000 | (entry << 11)``.  Other x86 vendors implement the
instruction differently; there sRGB mipmaps may differ in the last bit.

Generated with a C probe (``_mm256_rsqrt_ps`` over 0x3F800000 + i for
i < 2**24, every 8192th result kept, shifted right by 11, little-endian
uint16, zlib level 9, base64).
"""
import base64
import zlib

import numpy as np

_DATA = """
eNoFwQVgUOUWAOBz/s576S7phgkSk3BIt4AgIOHo7kmXdDc8ukO6u1twdA4m7YhJSE/gfd/n8GP4NnwV/hM+CR+F98L48GZ4
NbwYxoZnwpPh0fBguDfcGW4NN4Zrw1Xh8nBxOD+cE84Ip4QTwrHhyHBYOCjsF8aEPcOuYcewbdgqbBE2DRuFDcK6Yc2walgp
jArLhqXDEuHXYeGwQJgnzBFmCzOF6cLUYfLQhyYUIQm/BEnBu+B18CJIDB4HD4N7QXwQF1wLLgXng7PB6eB4cCQ4EOwJdgZb
g03BumBNsCJYGiwM5gWzgxnBlGBiMDYYFQwPhgQDgr5Bn6BH0DXoGLQLWgUtg2ZB46BhUC+oE9QMqgaVgqigXPBtUDIoHkQE
hYL8Qe4gR5AtyBSkD9IEKYIwcIEOeECCLz7Jv/dv/Ev/j3/qE/wDf9fH+zh/zV/2F3ys/8Of9Mf8YX/A7/E7/Ta/2W/wv/tV
frlf4hf6eX62n+Gn+kl+vB/jR/hhfrAf4Pv6Pr6n7+Y7+fa+jY/2LfzPvrFv6Ov7ur6Wr+Yr++/9d76sj/QlfXEf4Qv7Aj6v
z+Wz+6w+k0/v0/iUPpn33njpmUf/2SW59+6Ne+Weu2fusXvk7rs77raLc9fdFXfRnXNn3Wl3wh11h9x+t8ftctvdFrfRrXNr
3Eq3zC1xC908N8fNdNPcZDfRjXOj3Qg3zA12A10/F+N6ue6uq+vk2rs2Ltq1dM1cE9fINXD1XB1X01VzVVxFF+XKuTKutCvh
irkIV9gVcHldbpfDZXNZXEaXzqV2KV0y5511ynFHHbhPNsm+t2/sv/aFTbRPbYJ9aO/bO/a2jbPX7RV7yZ63sfaMPWVP2KP2
kD1g99rddofdajfbDXadXWNX2eV2iV1k59u5dradaafZyXaiHWfH2JH2NzvUDrYDbD8bY3vZHrar7Ww72Ha2tY22LWwz28T+
ZH+09W1dW9vWsNVsZVvRRtnytqyNtKXsN7aYLWoL2wI2n81tc9rsNqvNbDPYdDa1TWmT28A6q6203BIL9pNJMh/MW/PavDTP
TaJ5YhLMQ3Pf3DXx5pa5aa6ZK+aSOW9izRlz2pw0x8wRc8jsN3vNbrPDbDNbzEaz3qw1q81Ks9wsNYvMAjPPzDGzzAwz1Uw2
E814M8aMMiPMcDPEDDIDTF8TY3qbnqab6WI6mQ6mrWltok1L08w0NY1NI/OjqWfqmtqmpqlmqphK5nsTZcqZMibSlDIlTDET
YYqYQqaAyWtym5wmu8lmMpuMJr1Ja1KblCaZCYwzxigjDDNovuhPOkl/0O/0G/1Kv9D/6Gf6iU7Qj/QDfVf/pW/rOH1DX9NX
9CV9Qcfqs/oPfUqf0Mf0EX1IH9D79B69U2/XW/VmvVGv12v1Gr1Kr9DL9BK9SC/Q8/T/9Gw9Q0/TU/QkPUGP02P0KD1CD9dD
9WA9UPfXfXWM7q176u66q+6sO+r2uq1uraN1S91c/6yb6J90Q91A19N1dW1dU1fXVXVlXVFX0N/pcrqMjtSldEn9jS6mI3QR
XUgX0Pl0Hp1L59Bf6aw6s86o0+u0Oo1OpVPoZDrQThuttNBMEw36i/qkktQH9U69Uf+ql+q5SlTP1BOVoB6pB+qeuqPi1S0V
p26oa+qKuqQuqHMqVp1Vf6hT6oQ6po6ow+qg2q/2qt1qp9qutqktapPaoNap39UatUqtUMvUErVILVTz1Vw1R81SM9V0NVVN
VhPVBDVOjVGj1Aj1mxqmhqhBaoDqr/qqGNVb9VQ9VDfVRXVSHVV71Va1VtHqF9VCNVNNVRP1k2qoGqj66gdVR9VSNVV1VVVV
VpXU9ypKlVflVBkVqUqpkuobVUxFqKKqsCqoCqh8Ko/KpXKq7Cqbyqoyq4wqvUqn0qhUKqVKrkLllVNGKSUVV1QRBeqz/CST
5Af5Tr6Vr+Ur+VI+l4nymXwiE+Tf8qG8L+/JOzJe3pZx8oa8Lq/Ky/KSvCDPy1h5Vp6Rp+VJeUIek0fkYXlQHpD75B65W+6U
2+U2uUVukhvlerlO/i5Xy1VyhVwul8rFcpFcIOfJuXKOnC1nyulympwiJ8uJcrwcJ8fI0XKkHCGHy6FyiBwkB8r+sq/8VfaR
vWVP2UN2k11kZ9lRdpDtZFvZWkbLX2QL2Vz+LJvKxvIn2VA2kPXlD7KurC1ryRqyuqwqq8hKsqKsIL+T5WVZWUZGytKypCwh
i8tiMkIWlYVlIVlA5pd5ZR6ZS+aQ2WU2mVVmlplkBpleppVpZCqZUiaXyWQgvbTSSCWl5JJJKlGC/Cw+iSTxUbwX78Qb8Vq8
Ei/Fc/GPeCaeisciQTwSD8UDcU/cFX+JeHFLxIkb4rq4Kq6IS+KiuCDOiVhxVpwRp8UpcUIcF8fEEXFYHBQHxD6xV+wRu8RO
sV1sE1vEZrFJbBDrxVrxu1gtVomVYrlYJpaIRWK+mCtmixliqpgkJoixYpT4TQwVg8UA0Vf0Eb1Ed9FFdBTtRBsRLVqIZqKJ
aCQaiHqijqgpqosqoqKIEuVFGVFalBTFRYQoIgqKfCKPyCm+EllFJpFepBWpRAoRCieMkIILIr7wT/wjf8/f8Ff8BU/kT3kC
f8Tv8zs8nsfxG/wqv8wv8HP8LP+Dn+TH+BF+kO/ne/guvp1v5Zv4Br6Wr+Gr+HK+lC/iC/hcPofP5NP5FD6Jj+dj+Wg+gg/n
Q/gg3p/35TG8F+/Bu/LOvCNvx9vwaN6SN+dNeWPeiDfg9XgdXovX4FV5ZV6RR/HyvCyP5KV4CV6MR/AivCDPz/PyXDwH/4pn
4Zl4Bp6Op+YpeXIecMcNV5xzypF/Yf+xj+w9e8v+ZS/Zc5bInrAE9og9YHfZX+w2i2M32FV2mV1k51ksO8NOs5PsODvKDrED
bB/bw3axHWwr28w2svVsLVvDVrLlbClbzBay+Wwum81msulsKpvMJrLxbCwbxUaw4WwoG8wGsv6sL4thvVkP1o11YZ1YB9aO
tWGt2C+sBWvGmrLGrBH7kdVjdVltVpNVZ1VZZVaRVWDfsXKsDItkpVgJVpx9zYqywqwgy8/ystwsJ8vOsrEsLBPLwNKxNCwV
S8GSsYA5ZphigjFGGLDP9BNNoh/oO/qG/ktf0uc0kT6lj+nf9CG9T+/SOzSe3qI36XV6lV6mF+l5GkvP0jP0ND1Jj9Oj9DA9
SPfTfXQP3UV30G10C91EN9D1dC1dQ1fRFXQZXUIX04V0Pp1L59BZdCadTqfSyXQiHU/H0TF0FB1Bh9NhdAgdRAfQfrQvjaG9
aU/anXajXWgn2oG2o21paxpNW9LmtBltShvTRrQhbUDr0bq0Dq1Fa9BqtCqtTCvSCjSKlqdl6bc0kpaiJWhxWoxG0CK0MC1I
89O8NA/NRXPQ7DQbzUIz0Yw0PU1L09BUNAVNTkPqqaWGKioop5QiBfqZ/EeSyAfyjrwlr8kr8pI8J4nkGXlCEsjf5CG5T+6R
O+QvcpvEkZvkOrlKrpBL5AI5T2LJn+QMOU1OkRPkODlKDpND5ADZR/aS3WQX2UG2ka1kM9lENpB1ZC1ZQ1aTlWQFWUaWkMVk
IVlA5pG5ZA6ZRWaS6WQamUImk4lkPBlHxpDRZCQZQYaTYWQIGUwGkv6kH/mVxJDepBfpQbqTrqQL6UQ6kvakHWlDWpFo0pK0
IM3Iz6QJaUwakYakAalPfiB1SW1Si9Qg1UlVUoVUIhVJBRJFypNypCz5lkSSUqQk+YYUJ1+TCFKEFCYFSQGSj+QluUkukpNk
J1+RrCQLyUQykvQkHUlDUpNUJAVJTkISEEcsMUQRSThhhBAkQD7jJ0zCj/ge3+FbfI3/4kt8gc8xEZ/hE3yMCfgIH+J9vId3
8S+Mx1sYhzfxOl7DK3gZL+EFPI/n8E88i3/gaTyFJ/A4HsMjeBgP4gHcj3txD+7GnbgDt+NW3IKbcCNuwHW4Fn/H1bgKV+Jy
XIZLcTEuwoU4H+fhXJyDs3EWzsDpOA2n4GSchBNwPI7DMTgaR+FI/A2H4zAcgoNxEA7A/tgPf8UY7IO9sSf2wO7YFbtgZ+yE
HbA9tsM22BpbYTS2xBbYHH/GptgEG2MjbIg/Yn2shz9gXayNtbAm1sBqWBWrYGWsiN9jBYzC8lgOy2IZjMTSWApL4jdYHIvh
11gUi2BhLIQFMD/mw7yYG3NhTsyB2TEbZsUsmBkzYgZMj+kwLabGVJgSU2AyDDFAjw4NalQoUSBDigQRAT/DJ/gPkuAjvId3
8BbewGt4BS/hBTyHfyARnsITeAwJ8Dc8hAdwH+7BXbgD8XAbbkEc3IQbcA2uwhW4DJfgIpyHcxALf8JZOAOn4RSchBNwHI7B
UTgMh+AgHID9sA/2wm7YBTthB2yHbbAVNsMm2AgbYD2sg7WwBlbDKlgJK2A5LIOlsBgWwUJYAPNhHsyF/8EcmAUzYQZMh2kw
FabAZJgEE2A8jIOxMAZGwygYCSNgOAyDoTAEBsMgGAgDoD/0g74QA32gN/SCntADukM36ApdoDN0gg7QHtpBW2gDraEVRMMv
0BJaQHNoBk2hCTSGn6ARNIQfoQHUh3rwA9SFOlAbakFNqA7VoCpUgcpQCSrC91ABouA7KA/loCyUgW8hEkpDKSgJJaA4FIOv
IQKKQhEoDIWgIBSA/JAP8kIeyA25ICfkgOzwFWSDrJAFMkMmyAgZID2kg7SQBlJDKkgJKSA5JIMQAvDgwIIBDQokCODAgAIB
hP8DeGYfRw==
"""

#: 2048 twelve-bit mantissas, indexed by (exponent parity << 10) | top 10 mantissa bits.
TABLE = np.frombuffer(zlib.decompress(base64.b64decode("".join(_DATA.split()))), "<u2").astype(np.int64)
