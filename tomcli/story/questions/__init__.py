"""Questions answered on the story: the model queries, the answer of each form, the forms' table."""
