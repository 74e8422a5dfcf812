"""Small space classes with the Gymnasium spaces' interface (``shape``, ``dtype``, ``n``,
``sample()``, ``contains()``, ``seed()``), so fieldcov needs neither Gymnasium nor PettingZoo.
Each space draws from its own ``numpy.random.Generator``; ``seed(s)`` makes its samples
reproducible."""

import numpy as np


class Space:
    """Base class: a shape, a dtype and a seeded generator."""

    def __init__(self, shape, dtype, seed=None):
        self._shape = tuple(shape) if shape is not None else None
        self.dtype = np.dtype(dtype) if dtype is not None else None
        self._np_random = np.random.default_rng(seed)

    @property
    def shape(self):
        return self._shape

    @property
    def np_random(self):
        return self._np_random

    def seed(self, seed=None):
        """Reseeds the space's generator; returns [seed]."""
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def __contains__(self, x):
        return self.contains(x)


class Discrete(Space):
    """The integers start .. start + n - 1 (a robot's moves: 0 left, 1 up, 2 right, 3 down, then
    the diagonals up_left, up_right, down_left, down_right with 8 moves)."""

    def __init__(self, n, seed=None, start=0):
        if int(n) < 1:
            raise ValueError("Discrete: n must be positive")
        super().__init__((), np.int64, seed)
        self.n = int(n)
        self.start = int(start)
        self._block, self._next = [], 0

    def sample(self, mask=None):
        """A uniform draw; with `mask` (n values of 0 / 1, dtype int8) among the 1s only (the
        first action when the mask is all zeros, as Gymnasium's start)."""
        if mask is not None:
            mask = np.asarray(mask)
            if mask.shape != (self.n,):
                raise ValueError(f"Discrete.sample: mask of shape {mask.shape}, expected ({self.n},)")
            allowed = np.flatnonzero(mask)
            if allowed.size == 0:
                return self.start
            return int(self.start + self._np_random.choice(allowed))
        # Draws come from a block of 1024 drawn at once (a numpy call per draw costs more than
        # an env step); the sequence depends only on the seed.
        if self._next >= len(self._block):
            self._block = (self.start + self._np_random.integers(self.n, size=1024)).tolist()
            self._next = 0
        self._next += 1
        return self._block[self._next - 1]

    def seed(self, seed=None):
        self._block, self._next = [], 0
        return super().seed(seed)

    def contains(self, x):
        if isinstance(x, (int, np.integer)):
            v = int(x)
        elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            v = int(x)
        else:
            return False
        return self.start <= v < self.start + self.n

    def __repr__(self):
        return f"Discrete({self.n})"

    def __eq__(self, other):
        return isinstance(other, Discrete) and other.n == self.n and other.start == self.start

    __hash__ = object.__hash__


class Box(Space):
    """Integer or real arrays of one shape within [low, high] (observations: cell types 0..5)."""

    def __init__(self, low, high, shape, dtype=np.float32, seed=None):
        super().__init__(shape, dtype, seed)
        self.low = np.full(self._shape, low, dtype=self.dtype)
        self.high = np.full(self._shape, high, dtype=self.dtype)

    def sample(self):
        if np.issubdtype(self.dtype, np.integer):
            return self._np_random.integers(self.low, self.high, endpoint=True,
                                            dtype=self.dtype)
        return self._np_random.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            return False
        if x.shape != self._shape or not np.can_cast(x.dtype, self.dtype):
            return False
        return bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self._shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and other.shape == self.shape and other.dtype == self.dtype
                and np.array_equal(other.low, self.low) and np.array_equal(other.high, self.high))

    __hash__ = object.__hash__


class MultiDiscrete(Space):
    """An array of integers, entry i in 0 .. nvec[i] - 1 (a vector env's joint actions)."""

    def __init__(self, nvec, seed=None):
        nvec = np.asarray(nvec, dtype=np.int64)
        super().__init__(nvec.shape, np.int64, seed)
        self.nvec = nvec

    def sample(self):
        return self._np_random.integers(0, self.nvec, dtype=np.int64)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self._shape and np.issubdtype(x.dtype, np.integer)
                and bool(np.all(x >= 0) and np.all(x < self.nvec)))

    def __repr__(self):
        return f"MultiDiscrete(shape={self._shape}, n={int(self.nvec.flat[0])})"
