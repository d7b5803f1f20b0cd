"""`tom shell`: tell a story line by line and ask about it, in the style of litecli.

app.py runs the loop, state.py holds the session and prints answers, commands.py is
the registry of `:commands` (other modules add theirs with its `@command` decorator),
completer.py completes sentences and names, history.py finds the history file.
"""
