"""The sentence kinds: each module registers its sentences' handlers (`tomcli.story.handlers`)."""
