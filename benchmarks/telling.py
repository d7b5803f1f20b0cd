"""How fast the general engine (tomcli/logic/edge_conditioned.py) follows watching and telling.

    .venv/bin/python benchmarks/telling.py

Stories of k agents in one room who leave one by one after moving a marble, then tell
each other where it is (every agent tells the next, then announces), 10 to 200 tellings,
under Hi-ToM's trust rule.  Prints the tellings, the worlds of the final plausibility
model, the time to tell the story, and the time to answer a fourth-order question.
"""

from __future__ import annotations

import time

from tomcli.story.session import Session

AGENTS = ("Ann", "Bob", "Cat", "Dan", "Eve")


def story(tellings: int) -> list[str]:
    lines = [
        "Agents trust those who left after them.",
        f"{', '.join(AGENTS[:-1])} and {AGENTS[-1]} are in the room.",
    ]
    lines.append("Ann puts the marble in box 1.")
    for number, agent in enumerate(AGENTS):
        lines += [f"{agent} moves the marble to box {number % 3 + 1}.", f"{agent} leaves the room."]
    for t in range(tellings):
        speaker, listener = AGENTS[t % 5], AGENTS[(t + 1) % 5]
        lines.append(f"{speaker} tells {listener} that the marble is in box {t % 3 + 1}.")
        if t % 10 == 9:
            lines.append(f"{speaker} announces that the marble is in box {(t + 1) % 3 + 1}.")
    return lines


def main() -> None:
    question = "Where does Ann think Bob thinks Cat thinks Dan thinks the marble is?"
    for tellings in (10, 50, 200):
        lines = story(tellings)
        start = time.perf_counter()
        session = Session("<benchmark>")
        for line in lines:
            session.feed(line)
        told = time.perf_counter() - start
        start = time.perf_counter()
        (reply,) = session.feed(question)
        asked = time.perf_counter() - start
        worlds = len(session.story.engine.model)  # type: ignore[attr-defined]
        print(
            f"{tellings:>4} tellings  {worlds:>4} worlds  story {told * 1000:8.1f} ms"
            f"  ({told / len(lines) * 1000:.2f} ms a line)  4th-order question {asked * 1000:.2f} ms"
            f"  -> {reply.answer.say}"
        )


if __name__ == "__main__":
    main()
