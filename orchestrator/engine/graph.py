"""Connections between slaves, the evaluation order they imply, and algebraic-loop detection.

Within one communication point, slave B must be evaluated after slave A when a connection
A.y -> B.u is not delayed and A.y depends directly on an input of A (feedthrough): otherwise B
would see A's output from before A's inputs were updated. Outputs without feedthrough are
already valid at t (they come from A's previous step), so they impose no order. A cycle of such
constraints is an algebraic loop: it has no consistent evaluation order unless one connection in
it is declared delayed (it then carries its source's value from the previous communication point).

An FMU output without a dependency list (FMI 2.0 then says it may depend on every input) is assumed
to have feedthrough, but a loop that exists only through such assumptions is no contradiction: the
loop's connections from those outputs are run as Jacobi runs them (the consumer gets the value the
source held before its inputs were set at this point) and every other connection keeps the order
(docs/exchange-semantics.md).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from orchestrator.engine.slave import Variable
from orchestrator.engine.types import CONVERSIONS, TypeRuleError, converter, is_number
from orchestrator.errors import AlgebraicLoopError
from orchestrator.settings import setting


@dataclass(frozen=True)
class Connection:
    """``src.out -> dst.in``, value = gain * source + offset."""

    src: str
    src_var: str
    dst: str
    dst_var: str
    gain: float = setting(1.0, "the destination gets gain * source + offset")
    offset: float = setting(0.0, "added after the gain")
    delayed: bool = setting(False, "carry the source's value from the previous communication point")
    initial: float = setting(0.0, "delayed: the value carried at the first point")
    convert: str | None = setting(None, "narrowing into an integer type: how to get there", choices=CONVERSIONS)
    threshold: float | None = setting(None, "narrowing into a Boolean: true when the value is greater than this")

    def __str__(self) -> str:
        return f"{self.src}.{self.src_var} -> {self.dst}.{self.dst_var}"

    def converter(self, src_type: str, dst_type: str) -> Callable[[Any], Any] | None:
        """What this connection applies to a value after its gain and offset (None: nothing).

        A gain or an offset makes a Float64 of any number, so the rules of orchestrator.engine.types
        then apply from Float64.

        Raises
        ------
        TypeRuleError
            The types cannot be joined as this connection asks.
        """
        scaled = self.gain != 1.0 or self.offset != 0.0
        if scaled and not is_number(src_type):
            raise TypeRuleError(f"gain and offset apply to numbers, not to {src_type}")
        return converter("Float64" if scaled else src_type, dst_type, self.convert, self.threshold)


def ordering_edges(
    variables: Mapping[str, Mapping[str, Variable]], connections: Iterable[Connection]
) -> list[Connection]:
    """The connections that constrain the order: not delayed, and the source output has feedthrough."""
    return [c for c in connections if not c.delayed and variables[c.src][c.src_var].feedthrough]


def _loops(names: list[str], edges: list[Connection]) -> dict[str, int]:
    """The slaves on a cycle of ``edges``, each with the number of its loop (its strongly connected
    component; a slave feeding itself is a loop of one)."""
    succ: dict[str, list[str]] = {n: [] for n in names}
    for c in edges:
        succ[c.src].append(c.dst)
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: dict[str, int] = {}
    for root in names:  # Tarjan's algorithm without recursion: a long chain must not hit the limit
        if root in index:
            continue
        index[root] = low[root] = len(index)
        stack.append(root)
        on.add(root)
        work = [(root, iter(succ[root]))]
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component: list[str] = []
                    while not component or component[-1] != node:
                        component.append(stack.pop())
                        on.discard(component[-1])
                    if len(component) > 1 or node in succ[node]:
                        number = len(set(out.values()))
                        out.update(dict.fromkeys(component, number))
            elif child not in index:
                index[child] = low[child] = len(index)
                stack.append(child)
                on.add(child)
                work.append((child, iter(succ[child])))
            elif child in on:
                low[node] = min(low[node], index[child])
    return out


def loop_breaks(
    names: list[str], variables: Mapping[str, Mapping[str, Variable]], connections: Iterable[Connection]
) -> list[Connection]:
    """The connections Gauss-Seidel runs as Jacobi: inside a loop, from an output whose feedthrough is
    only assumed (an FMU that declares no dependencies for it)."""
    edges = ordering_edges(variables, connections)
    loops = _loops(names, edges)
    return [
        c
        for c in edges
        if c.src in loops and loops[c.src] == loops.get(c.dst) and not variables[c.src][c.src_var].dependencies_declared
    ]


def plan_order(
    names: list[str], variables: Mapping[str, Mapping[str, Variable]], connections: Iterable[Connection]
) -> tuple[list[str], list[Connection]]:
    """The Gauss-Seidel order and the connections run as Jacobi to get it (see :func:`loop_breaks`).

    Raises
    ------
    AlgebraicLoopError
        A loop remains through declared feedthrough.
    """
    connections = list(connections)
    broken = loop_breaks(names, variables, connections)
    kept = [c for c in connections if c not in broken] if broken else connections
    return evaluation_order(names, variables, kept), broken


def evaluation_order(
    names: list[str], variables: Mapping[str, Mapping[str, Variable]], connections: Iterable[Connection]
) -> list[str]:
    """Order in which slaves are evaluated at a communication point (Gauss-Seidel), every
    connection kept (:func:`plan_order` first runs loops of assumed feedthrough as Jacobi).

    Parameters
    ----------
    names : list of str
        Slave names; ties are broken by this order, so the result is deterministic.
    variables : mapping
        Each slave's declared variables.
    connections : iterable of Connection

    Returns
    -------
    list of str

    Raises
    ------
    AlgebraicLoopError
        Naming the connections of one cycle.
    """
    edges = ordering_edges(variables, connections)
    for c in edges:
        if c.src == c.dst:
            raise AlgebraicLoopError([c])
    succ: dict[str, list[Connection]] = {n: [] for n in names}
    indeg = dict.fromkeys(names, 0)
    for c in edges:
        succ[c.src].append(c)
        indeg[c.dst] += 1
    order: list[str] = []
    ready = [n for n in names if indeg[n] == 0]
    while ready:
        n = ready.pop(0)
        order.append(n)
        for c in succ[n]:
            indeg[c.dst] -= 1
            if indeg[c.dst] == 0:
                ready.append(c.dst)
                ready.sort(key=names.index)
    if len(order) < len(names):
        raise AlgebraicLoopError(_find_cycle([n for n in names if n not in order], succ))
    return order


def _find_cycle(remaining: list[str], succ: Mapping[str, list[Connection]]) -> list[Connection]:
    """One cycle among the slaves that could not be ordered, as its connections in flow order.

    Every slave left over still has a constraining predecessor that is left over too, so walking
    predecessors must revisit a slave; the walk between the two visits is a cycle.
    """
    left = set(remaining)
    pred = {n: [c for cs in succ.values() for c in cs if c.dst == n and c.src in left] for n in remaining}
    walk: list[Connection] = []
    seen = {remaining[0]: 0}
    node = remaining[0]
    while True:
        edge = pred[node][0]
        walk.append(edge)
        node = edge.src
        if node in seen:
            return list(reversed(walk[seen[node] :]))
        seen[node] = len(walk)
