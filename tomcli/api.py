"""tomcli from Python: tell a story, ask it questions, look at the belief state.

    >>> import tomcli
    >>> tom = tomcli.Tom()
    >>> tom.tell("Sally and Anne are in the room. Sally puts the marble in the basket.")
    []
    >>> tom.tell("Sally leaves. Anne moves the marble to the box.")
    []
    >>> answer = tom.ask("Where does Sally believe the marble is?")
    >>> answer.value, answer.say, str(answer.formula)
    (('basket',), 'Sally believes the marble is in the basket.', 'B_Sally In(marble, x)')

Sentences and questions are the story language of the README, read by the same grammar as
`tom run`; a sentence that cannot be read or cannot have happened raises `TomError` (with
its line and column) and changes nothing.
"""

from __future__ import annotations

from dataclasses import replace

from tomcli.errors import TomError
from tomcli.language import ast
from tomcli.language.parser import parse_line
from tomcli.logic.bisimulation import contract
from tomcli.logic.engines import DEFAULT_ENGINES, preferring
from tomcli.logic.formulas import Formula
from tomcli.logic.models import EpistemicState
from tomcli.story.announcements import SILENT
from tomcli.story.questions.answer import Answer
from tomcli.story.session import Session


class Tom:
    """A story told sentence by sentence, and the beliefs of everyone in it, to any depth.

    `open_containers`: entering a room shows what its containers hold (ToMi, Hi-ToM);
    `trust`: whom listeners believe when told something (`everyone`, `nobody`, `hitom`);
    `engines`: the belief engines to use, first that supports each action (see README, Engines).
    """

    def __init__(
        self,
        *,
        open_containers: bool = False,
        trust: str = "everyone",
        engines: tuple[str, ...] = DEFAULT_ENGINES,
        source: str = "<python>",
    ) -> None:
        self._session = Session(
            source, engines=engines, open_containers=open_containers, trust=ast.TrustPolicy(trust)
        )
        self._line = 0

    def tell(self, text: str) -> list[Answer]:
        """Tell one or more lines of story; return the answers to any questions among them.

        All or nothing: if any line is refused, none of `text` is kept.
        """
        mark = self._session.mark()
        answers: list[Answer] = []
        try:
            for line in (part.removesuffix("\r") for part in text.split("\n")):  # `\r\n` ends a line too
                self._line += 1
                answers.extend(
                    reply.answer for reply in self._session.feed(line, self._line) if reply.kind != SILENT
                )
        except TomError:
            self._session.rollback(mark)
            raise
        return answers

    def ask(self, question: str) -> Answer:
        """Answer one question (English or a formal query such as `B_Sally In(marble, x)`)."""
        items = parse_line(question)
        if len(items) != 1 or not isinstance(items[0], ast.Asked | ast.Announcing):
            raise TomError(
                "ask takes one question",
                source=self._session.source,
                text=question,
                expected="a question, e.g. 'Where does Sally believe the marble is?'",
                hint="tell story sentences with tell(...)",
            )
        self._line += 1
        replies = [reply for reply in self._session.feed(question, self._line) if reply.kind != SILENT]
        if not replies:  # an announcement the robot keeps to itself: nobody holds a false belief
            raise TomError(
                "nothing to announce: nobody has a false belief about it",
                source=self._session.source,
                text=question,
            )
        return replies[0].answer

    def holds(self, formula: Formula) -> bool:
        """Does a formula (`tomcli.logic.formulas`) hold at the actual world?"""
        return self._session.story.holds(formula)

    def undo(self) -> str:
        """Take back the last line told; return it."""
        if not self._session.accepted:
            raise TomError("nothing to undo: the story is empty", source=self._session.source)
        _, text = self._session.accepted[-1]
        self._session.rollback(self._session.mark() - 1)
        return text

    @property
    def lines(self) -> tuple[str, ...]:
        """The story lines told so far (refused ones are not kept)."""
        return tuple(text for _, text in self._session.accepted)

    @property
    def agents(self) -> tuple[str, ...]:
        """The agents named so far, in the order the story first named them."""
        return tuple(self._session.story.world.agents)

    @property
    def objects(self) -> tuple[str, ...]:
        return tuple(sorted(self._session.story.world.objects))

    @property
    def containers(self) -> tuple[str, ...]:
        return tuple(sorted(self._session.story.world.containers))

    def state(self) -> EpistemicState:
        """The epistemic state as a Kripke model (Definition 2), bisimilar worlds merged.

        Replays the story on the explicit engine (Definition 3), as `tom draw` does; world 0
        is the actual world.  Stories with telling are shown by their belief relation.
        """
        explicit = replace(self._session, engines=preferring("explicit"))
        for number, text in self._session.accepted:
            explicit.feed(text, number)
        return contract(explicit.story.engine.explicit_state()).state


def load(
    path: str,
    *,
    open_containers: bool = False,
    trust: str = "everyone",
    engines: tuple[str, ...] = DEFAULT_ENGINES,
) -> Tom:
    """A `Tom` told every line of a story file (its questions are answered on the way)."""
    from tomcli.sources import read_lines

    tom = Tom(open_containers=open_containers, trust=trust, engines=engines, source=path)
    tom.tell("\n".join(read_lines(path)))
    return tom
