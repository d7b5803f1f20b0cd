"""Questions answered on the story: the model queries, each form's answer, the table of forms.

Importing the package registers the forms (`tomcli.story.questions.forms`), so `ask` finds them.
"""

from tomcli.story.questions import forms, goals  # noqa: F401  (importing them registers the question forms)
