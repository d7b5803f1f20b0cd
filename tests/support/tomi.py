"""Benchmark stories in the ToMi format, for the tests of `tom eval` and its readers."""

STORY = """\
1 Mia hates the red_pepper
2 Theo entered the sun_room.
3 Mia entered the sun_room.
4 The plum is in the blue_crate.
5 Mia exited the sun_room.
6 Theo moved the plum to the green_tub.
7 Where will Mia look for the plum?\tblue_crate\t1
8 Where is the plum really?\tgreen_tub\t1
1 Ava entered the garage.
2 Ben entered the garage.
3 The lime is in the red_box.
4 Ben exited the garage.
5 Ava moved the lime to the green_bin.
6 Ava exited the garage.
7 Ben entered the garage.
8 Where does Ava think that Ben searches for the lime?\tgreen_bin\t1
9 Where was the lime at the beginning?\tred_box\t1
"""
TRACE = "a,b,first_order_1_tom,false_belief\na,reality,true_belief\nx,second_order_0_no_tom,y\nmemory,t\n"

REFUSED = """\
1 Ava entered the garage.
2 The lime is in the red_box.
3 Ava hung out in the garage.
4 Where is the lime really?\tred_box\t1
5 Where was the lime at the beginning?\tred_box\t1
1 Ben entered the den.
2 Ben hung out in the den.
3 Where is Ben really?\tden\t1
1 Ava entered the garage.
2 The lime is in the red_box.
3 Where is the lime hiding?\tred_box\t1
"""
