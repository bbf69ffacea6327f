begin_version
3
end_version
begin_metric
1
end_metric
63
begin_variable
var1
-1
2
Atom f_robotat_start()
NegatedAtom f_robotat_start()
end_variable
begin_variable
var0
-1
2
Atom f_isopen_cabinet_5()
NegatedAtom f_isopen_cabinet_5()
end_variable
begin_variable
var2
-1
2
Atom f_isopen_microwave_0()
NegatedAtom f_isopen_microwave_0()
end_variable
begin_variable
var3
-1
2
Atom f_issliced_potato_0()
NegatedAtom f_issliced_potato_0()
end_variable
begin_variable
var4
-1
2
Atom f_issliced_potato_1()
NegatedAtom f_issliced_potato_1()
end_variable
begin_variable
var5
-1
2
Atom f_isobserved_potatosliced_from_potato_0_1()
NegatedAtom f_isobserved_potatosliced_from_potato_0_1()
end_variable
begin_variable
var6
-1
2
Atom f_isobserved_potatosliced_from_potato_1_1()
NegatedAtom f_isobserved_potatosliced_from_potato_1_1()
end_variable
begin_variable
var7
-1
2
Atom f_isblocked_kettle_0()
NegatedAtom f_isblocked_kettle_0()
end_variable
begin_variable
var8
-1
2
Atom f_isblocked_pan_0()
NegatedAtom f_isblocked_pan_0()
end_variable
begin_variable
var9
-1
2
Atom f_isblocked_pot_0()
NegatedAtom f_isblocked_pot_0()
end_variable
begin_variable
var10
-1
2
Atom f_isblocked_potato_0()
NegatedAtom f_isblocked_potato_0()
end_variable
begin_variable
var11
-1
2
Atom f_isblocked_potato_1()
NegatedAtom f_isblocked_potato_1()
end_variable
begin_variable
var12
-1
2
Atom f_isblocked_potatosliced_from_potato_0_1()
NegatedAtom f_isblocked_potatosliced_from_potato_0_1()
end_variable
begin_variable
var13
-1
2
Atom f_isblocked_potatosliced_from_potato_1_1()
NegatedAtom f_isblocked_potatosliced_from_potato_1_1()
end_variable
begin_variable
var14
-1
2
Atom f_parentreceptacles_kettle_0_cabinet_5()
NegatedAtom f_parentreceptacles_kettle_0_cabinet_5()
end_variable
begin_variable
var15
-1
2
Atom f_parentreceptacles_pan_0_cabinet_5()
NegatedAtom f_parentreceptacles_pan_0_cabinet_5()
end_variable
begin_variable
var16
-1
2
Atom f_parentreceptacles_pot_0_cabinet_5()
NegatedAtom f_parentreceptacles_pot_0_cabinet_5()
end_variable
begin_variable
var17
-1
2
Atom f_parentreceptacles_potato_0_microwave_0()
NegatedAtom f_parentreceptacles_potato_0_microwave_0()
end_variable
begin_variable
var18
-1
2
Atom f_parentreceptacles_potato_1_microwave_0()
NegatedAtom f_parentreceptacles_potato_1_microwave_0()
end_variable
begin_variable
var19
-1
2
Atom f_parentreceptacles_potatosliced_from_potato_0_1_microwave_0()
NegatedAtom f_parentreceptacles_potatosliced_from_potato_0_1_microwave_0()
end_variable
begin_variable
var20
-1
2
Atom f_parentreceptacles_potatosliced_from_potato_1_1_microwave_0()
NegatedAtom f_parentreceptacles_potatosliced_from_potato_1_1_microwave_0()
end_variable
begin_variable
var21
-1
4
Atom f_parentreceptacles_kettle_0_stoveburner_0()
Atom f_parentreceptacles_pan_0_stoveburner_0()
Atom f_parentreceptacles_pot_0_stoveburner_0()
Atom f_slotfree_stoveburner_0()
end_variable
begin_variable
var22
-1
4
Atom f_parentreceptacles_kettle_0_stoveburner_1()
Atom f_parentreceptacles_pan_0_stoveburner_1()
Atom f_parentreceptacles_pot_0_stoveburner_1()
Atom f_slotfree_stoveburner_1()
end_variable
begin_variable
var23
-1
4
Atom f_parentreceptacles_kettle_0_stoveburner_2()
Atom f_parentreceptacles_pan_0_stoveburner_2()
Atom f_parentreceptacles_pot_0_stoveburner_2()
Atom f_slotfree_stoveburner_2()
end_variable
begin_variable
var24
-1
2
Atom f_robotat_cabinet_5()
NegatedAtom f_robotat_cabinet_5()
end_variable
begin_variable
var25
-1
2
Atom f_robotat_countertop_1()
NegatedAtom f_robotat_countertop_1()
end_variable
begin_variable
var26
-1
2
Atom f_robotat_countertop_2()
NegatedAtom f_robotat_countertop_2()
end_variable
begin_variable
var27
-1
2
Atom f_robotat_kettle_0()
NegatedAtom f_robotat_kettle_0()
end_variable
begin_variable
var28
-1
2
Atom f_robotat_knife_0()
NegatedAtom f_robotat_knife_0()
end_variable
begin_variable
var29
-1
2
Atom f_robotat_microwave_0()
NegatedAtom f_robotat_microwave_0()
end_variable
begin_variable
var30
-1
2
Atom f_robotat_pan_0()
NegatedAtom f_robotat_pan_0()
end_variable
begin_variable
var31
-1
2
Atom f_robotat_pot_0()
NegatedAtom f_robotat_pot_0()
end_variable
begin_variable
var32
-1
2
Atom f_robotat_potato_0()
NegatedAtom f_robotat_potato_0()
end_variable
begin_variable
var33
-1
2
Atom f_robotat_potato_1()
NegatedAtom f_robotat_potato_1()
end_variable
begin_variable
var34
-1
2
Atom f_robotat_potatosliced_from_potato_0_1()
NegatedAtom f_robotat_potatosliced_from_potato_0_1()
end_variable
begin_variable
var35
-1
2
Atom f_robotat_potatosliced_from_potato_1_1()
NegatedAtom f_robotat_potatosliced_from_potato_1_1()
end_variable
begin_variable
var36
-1
2
Atom f_robotat_stoveburner_0()
NegatedAtom f_robotat_stoveburner_0()
end_variable
begin_variable
var37
-1
2
Atom f_robotat_stoveburner_1()
NegatedAtom f_robotat_stoveburner_1()
end_variable
begin_variable
var38
-1
9
Atom f_handempty()
Atom f_ispickedup_kettle_0()
Atom f_ispickedup_knife_0()
Atom f_ispickedup_pan_0()
Atom f_ispickedup_pot_0()
Atom f_ispickedup_potato_0()
Atom f_ispickedup_potato_1()
Atom f_ispickedup_potatosliced_from_potato_0_1()
Atom f_ispickedup_potatosliced_from_potato_1_1()
end_variable
begin_variable
var39
-1
2
Atom f_robotat_stoveburner_2()
NegatedAtom f_robotat_stoveburner_2()
end_variable
begin_variable
var40
-1
2
Atom f_robotat_stoveknob_0()
NegatedAtom f_robotat_stoveknob_0()
end_variable
begin_variable
var41
-1
2
Atom f_robotat_stoveknob_1()
NegatedAtom f_robotat_stoveknob_1()
end_variable
begin_variable
var42
-1
2
Atom f_robotat_stoveknob_2()
NegatedAtom f_robotat_stoveknob_2()
end_variable
begin_variable
var43
-1
2
Atom f_istoggled_microwave_0()
NegatedAtom f_istoggled_microwave_0()
end_variable
begin_variable
var48
-1
2
Atom f_istoggled_stoveknob_0()
NegatedAtom f_istoggled_stoveknob_0()
end_variable
begin_variable
var49
-1
2
Atom f_istoggled_stoveburner_0()
NegatedAtom f_istoggled_stoveburner_0()
end_variable
begin_variable
var46
-1
2
Atom f_istoggled_stoveknob_1()
NegatedAtom f_istoggled_stoveknob_1()
end_variable
begin_variable
var47
-1
2
Atom f_istoggled_stoveburner_1()
NegatedAtom f_istoggled_stoveburner_1()
end_variable
begin_variable
var44
-1
2
Atom f_istoggled_stoveknob_2()
NegatedAtom f_istoggled_stoveknob_2()
end_variable
begin_variable
var45
-1
2
Atom f_istoggled_stoveburner_2()
NegatedAtom f_istoggled_stoveburner_2()
end_variable
begin_variable
var52
-1
2
Atom f_parentreceptacles_potato_0_pot_0()
NegatedAtom f_parentreceptacles_potato_0_pot_0()
end_variable
begin_variable
var53
-1
2
Atom f_parentreceptacles_potatosliced_from_potato_0_1_pot_0()
NegatedAtom f_parentreceptacles_potatosliced_from_potato_0_1_pot_0()
end_variable
begin_variable
var50
-1
2
Atom f_parentreceptacles_potato_1_pot_0()
NegatedAtom f_parentreceptacles_potato_1_pot_0()
end_variable
begin_variable
var51
-1
2
Atom f_parentreceptacles_potatosliced_from_potato_1_1_pot_0()
NegatedAtom f_parentreceptacles_potatosliced_from_potato_1_1_pot_0()
end_variable
begin_variable
var56
-1
2
Atom f_parentreceptacles_potato_0_pan_0()
NegatedAtom f_parentreceptacles_potato_0_pan_0()
end_variable
begin_variable
var57
-1
2
Atom f_parentreceptacles_potatosliced_from_potato_0_1_pan_0()
NegatedAtom f_parentreceptacles_potatosliced_from_potato_0_1_pan_0()
end_variable
begin_variable
var54
-1
2
Atom f_parentreceptacles_potato_1_pan_0()
NegatedAtom f_parentreceptacles_potato_1_pan_0()
end_variable
begin_variable
var55
-1
2
Atom f_parentreceptacles_potatosliced_from_potato_1_1_pan_0()
NegatedAtom f_parentreceptacles_potatosliced_from_potato_1_1_pan_0()
end_variable
begin_variable
var59
-1
2
Atom f_ishot_pan_0()
NegatedAtom f_ishot_pan_0()
end_variable
begin_variable
var58
-1
2
Atom f_ishot_pot_0()
NegatedAtom f_ishot_pot_0()
end_variable
begin_variable
var61
-1
2
Atom f_iscooked_potatosliced_from_potato_0_1()
NegatedAtom f_iscooked_potatosliced_from_potato_0_1()
end_variable
begin_variable
var60
-1
2
Atom f_iscooked_potatosliced_from_potato_1_1()
NegatedAtom f_iscooked_potatosliced_from_potato_1_1()
end_variable
begin_variable
var62
-1
2
Atom f_goal_reached()
NegatedAtom f_goal_reached()
end_variable
280
begin_mutex_group
fw
2
1 0
0 0
end_mutex_group
begin_mutex_group
fw
2
0 0
2 0
end_mutex_group
begin_mutex_group
fw
2
0 0
3 0
end_mutex_group
begin_mutex_group
fw
2
0 0
4 0
end_mutex_group
begin_mutex_group
fw
2
0 0
5 0
end_mutex_group
begin_mutex_group
fw
2
0 0
6 0
end_mutex_group
begin_mutex_group
fw
2
0 0
7 0
end_mutex_group
begin_mutex_group
fw
2
0 0
8 1
end_mutex_group
begin_mutex_group
fw
2
0 0
9 0
end_mutex_group
begin_mutex_group
fw
2
0 0
10 0
end_mutex_group
begin_mutex_group
fw
2
0 0
11 0
end_mutex_group
begin_mutex_group
fw
2
0 0
12 0
end_mutex_group
begin_mutex_group
fw
2
0 0
13 0
end_mutex_group
begin_mutex_group
fw
2
0 0
14 0
end_mutex_group
begin_mutex_group
fw
2
0 0
15 1
end_mutex_group
begin_mutex_group
fw
2
0 0
16 0
end_mutex_group
begin_mutex_group
fw
2
0 0
17 0
end_mutex_group
begin_mutex_group
fw
2
0 0
18 0
end_mutex_group
begin_mutex_group
fw
2
0 0
19 0
end_mutex_group
begin_mutex_group
fw
2
0 0
20 0
end_mutex_group
begin_mutex_group
fw
2
0 0
21 0
end_mutex_group
begin_mutex_group
fw
2
0 0
21 1
end_mutex_group
begin_mutex_group
fw
2
0 0
21 3
end_mutex_group
begin_mutex_group
fw
2
0 0
22 0
end_mutex_group
begin_mutex_group
fw
2
0 0
22 1
end_mutex_group
begin_mutex_group
fw
2
0 0
22 2
end_mutex_group
begin_mutex_group
fw
2
0 0
23 1
end_mutex_group
begin_mutex_group
fw
2
0 0
23 2
end_mutex_group
begin_mutex_group
fw
2
0 0
23 3
end_mutex_group
begin_mutex_group
fw
2
0 0
24 0
end_mutex_group
begin_mutex_group
fw
2
0 0
25 0
end_mutex_group
begin_mutex_group
fw
2
0 0
26 0
end_mutex_group
begin_mutex_group
fw
2
0 0
27 0
end_mutex_group
begin_mutex_group
fw
2
0 0
28 0
end_mutex_group
begin_mutex_group
fw
2
0 0
29 0
end_mutex_group
begin_mutex_group
fw
2
0 0
30 0
end_mutex_group
begin_mutex_group
fw
2
0 0
31 0
end_mutex_group
begin_mutex_group
fw
2
0 0
32 0
end_mutex_group
begin_mutex_group
fw
2
0 0
33 0
end_mutex_group
begin_mutex_group
fw
2
0 0
34 0
end_mutex_group
begin_mutex_group
fw
2
0 0
35 0
end_mutex_group
begin_mutex_group
fw
2
0 0
36 0
end_mutex_group
begin_mutex_group
fw
2
0 0
37 0
end_mutex_group
begin_mutex_group
fw
2
0 0
38 1
end_mutex_group
begin_mutex_group
fw
2
0 0
38 2
end_mutex_group
begin_mutex_group
fw
2
0 0
38 3
end_mutex_group
begin_mutex_group
fw
2
0 0
38 4
end_mutex_group
begin_mutex_group
fw
2
0 0
38 5
end_mutex_group
begin_mutex_group
fw
2
0 0
38 6
end_mutex_group
begin_mutex_group
fw
2
0 0
38 7
end_mutex_group
begin_mutex_group
fw
2
0 0
38 8
end_mutex_group
begin_mutex_group
fw
2
0 0
39 0
end_mutex_group
begin_mutex_group
fw
2
0 0
40 0
end_mutex_group
begin_mutex_group
fw
2
0 0
41 0
end_mutex_group
begin_mutex_group
fw
2
0 0
42 0
end_mutex_group
begin_mutex_group
fw
2
0 0
43 0
end_mutex_group
begin_mutex_group
fw
2
0 0
44 0
end_mutex_group
begin_mutex_group
fw
2
0 0
45 0
end_mutex_group
begin_mutex_group
fw
2
0 0
46 0
end_mutex_group
begin_mutex_group
fw
2
0 0
47 0
end_mutex_group
begin_mutex_group
fw
2
0 0
48 0
end_mutex_group
begin_mutex_group
fw
2
0 0
49 0
end_mutex_group
begin_mutex_group
fw
2
0 0
50 0
end_mutex_group
begin_mutex_group
fw
2
0 0
51 0
end_mutex_group
begin_mutex_group
fw
2
0 0
52 0
end_mutex_group
begin_mutex_group
fw
2
0 0
53 0
end_mutex_group
begin_mutex_group
fw
2
0 0
54 0
end_mutex_group
begin_mutex_group
fw
2
0 0
55 0
end_mutex_group
begin_mutex_group
fw
2
0 0
56 0
end_mutex_group
begin_mutex_group
fw
2
0 0
57 0
end_mutex_group
begin_mutex_group
fw
2
0 0
58 0
end_mutex_group
begin_mutex_group
fw
2
0 0
59 0
end_mutex_group
begin_mutex_group
fw
2
0 0
60 0
end_mutex_group
begin_mutex_group
fw
2
0 0
61 0
end_mutex_group
begin_mutex_group
fw
2
0 0
62 0
end_mutex_group
begin_mutex_group
fw
2
2 0
43 0
end_mutex_group
begin_mutex_group
fw
2
3 0
5 1
end_mutex_group
begin_mutex_group
fw
2
3 1
5 0
end_mutex_group
begin_mutex_group
fw
2
3 1
19 0
end_mutex_group
begin_mutex_group
fw
2
3 1
34 0
end_mutex_group
begin_mutex_group
fw
2
3 1
38 7
end_mutex_group
begin_mutex_group
fw
2
3 1
51 0
end_mutex_group
begin_mutex_group
fw
2
3 1
55 0
end_mutex_group
begin_mutex_group
fw
2
4 0
6 1
end_mutex_group
begin_mutex_group
fw
2
4 1
6 0
end_mutex_group
begin_mutex_group
fw
2
4 1
20 0
end_mutex_group
begin_mutex_group
fw
2
4 1
35 0
end_mutex_group
begin_mutex_group
fw
2
4 1
38 8
end_mutex_group
begin_mutex_group
fw
2
4 1
53 0
end_mutex_group
begin_mutex_group
fw
2
4 1
57 0
end_mutex_group
begin_mutex_group
fw
2
5 1
19 0
end_mutex_group
begin_mutex_group
fw
2
5 1
34 0
end_mutex_group
begin_mutex_group
fw
2
5 1
38 7
end_mutex_group
begin_mutex_group
fw
2
5 1
51 0
end_mutex_group
begin_mutex_group
fw
2
5 1
55 0
end_mutex_group
begin_mutex_group
fw
2
6 1
20 0
end_mutex_group
begin_mutex_group
fw
2
6 1
35 0
end_mutex_group
begin_mutex_group
fw
2
6 1
38 8
end_mutex_group
begin_mutex_group
fw
2
6 1
53 0
end_mutex_group
begin_mutex_group
fw
2
6 1
57 0
end_mutex_group
begin_mutex_group
fw
2
14 0
38 1
end_mutex_group
begin_mutex_group
fw
2
15 0
38 3
end_mutex_group
begin_mutex_group
fw
2
16 0
38 4
end_mutex_group
begin_mutex_group
fw
2
17 0
38 5
end_mutex_group
begin_mutex_group
fw
2
17 0
50 0
end_mutex_group
begin_mutex_group
fw
2
17 0
54 0
end_mutex_group
begin_mutex_group
fw
2
18 0
38 6
end_mutex_group
begin_mutex_group
fw
2
18 0
52 0
end_mutex_group
begin_mutex_group
fw
2
18 0
56 0
end_mutex_group
begin_mutex_group
fw
2
19 0
38 7
end_mutex_group
begin_mutex_group
fw
2
20 0
38 8
end_mutex_group
begin_mutex_group
fw
2
24 0
25 0
end_mutex_group
begin_mutex_group
fw
2
24 0
26 0
end_mutex_group
begin_mutex_group
fw
2
24 0
27 0
end_mutex_group
begin_mutex_group
fw
2
24 0
28 0
end_mutex_group
begin_mutex_group
fw
2
24 0
29 0
end_mutex_group
begin_mutex_group
fw
2
24 0
30 0
end_mutex_group
begin_mutex_group
fw
2
24 0
31 0
end_mutex_group
begin_mutex_group
fw
2
24 0
32 0
end_mutex_group
begin_mutex_group
fw
2
24 0
33 0
end_mutex_group
begin_mutex_group
fw
2
24 0
34 0
end_mutex_group
begin_mutex_group
fw
2
24 0
35 0
end_mutex_group
begin_mutex_group
fw
2
24 0
36 0
end_mutex_group
begin_mutex_group
fw
2
24 0
37 0
end_mutex_group
begin_mutex_group
fw
2
24 0
39 0
end_mutex_group
begin_mutex_group
fw
2
24 0
40 0
end_mutex_group
begin_mutex_group
fw
2
24 0
41 0
end_mutex_group
begin_mutex_group
fw
2
24 0
42 0
end_mutex_group
begin_mutex_group
fw
2
25 0
26 0
end_mutex_group
begin_mutex_group
fw
2
25 0
27 0
end_mutex_group
begin_mutex_group
fw
2
25 0
28 0
end_mutex_group
begin_mutex_group
fw
2
25 0
29 0
end_mutex_group
begin_mutex_group
fw
2
25 0
30 0
end_mutex_group
begin_mutex_group
fw
2
25 0
31 0
end_mutex_group
begin_mutex_group
fw
2
25 0
32 0
end_mutex_group
begin_mutex_group
fw
2
25 0
33 0
end_mutex_group
begin_mutex_group
fw
2
25 0
34 0
end_mutex_group
begin_mutex_group
fw
2
25 0
35 0
end_mutex_group
begin_mutex_group
fw
2
25 0
36 0
end_mutex_group
begin_mutex_group
fw
2
25 0
37 0
end_mutex_group
begin_mutex_group
fw
2
25 0
39 0
end_mutex_group
begin_mutex_group
fw
2
25 0
40 0
end_mutex_group
begin_mutex_group
fw
2
25 0
41 0
end_mutex_group
begin_mutex_group
fw
2
25 0
42 0
end_mutex_group
begin_mutex_group
fw
2
26 0
27 0
end_mutex_group
begin_mutex_group
fw
2
26 0
28 0
end_mutex_group
begin_mutex_group
fw
2
26 0
29 0
end_mutex_group
begin_mutex_group
fw
2
26 0
30 0
end_mutex_group
begin_mutex_group
fw
2
26 0
31 0
end_mutex_group
begin_mutex_group
fw
2
26 0
32 0
end_mutex_group
begin_mutex_group
fw
2
26 0
33 0
end_mutex_group
begin_mutex_group
fw
2
26 0
34 0
end_mutex_group
begin_mutex_group
fw
2
26 0
35 0
end_mutex_group
begin_mutex_group
fw
2
26 0
36 0
end_mutex_group
begin_mutex_group
fw
2
26 0
37 0
end_mutex_group
begin_mutex_group
fw
2
26 0
39 0
end_mutex_group
begin_mutex_group
fw
2
26 0
40 0
end_mutex_group
begin_mutex_group
fw
2
26 0
41 0
end_mutex_group
begin_mutex_group
fw
2
26 0
42 0
end_mutex_group
begin_mutex_group
fw
2
27 0
28 0
end_mutex_group
begin_mutex_group
fw
2
27 0
29 0
end_mutex_group
begin_mutex_group
fw
2
27 0
30 0
end_mutex_group
begin_mutex_group
fw
2
27 0
31 0
end_mutex_group
begin_mutex_group
fw
2
27 0
32 0
end_mutex_group
begin_mutex_group
fw
2
27 0
33 0
end_mutex_group
begin_mutex_group
fw
2
27 0
34 0
end_mutex_group
begin_mutex_group
fw
2
27 0
35 0
end_mutex_group
begin_mutex_group
fw
2
27 0
36 0
end_mutex_group
begin_mutex_group
fw
2
27 0
37 0
end_mutex_group
begin_mutex_group
fw
2
27 0
39 0
end_mutex_group
begin_mutex_group
fw
2
27 0
40 0
end_mutex_group
begin_mutex_group
fw
2
27 0
41 0
end_mutex_group
begin_mutex_group
fw
2
27 0
42 0
end_mutex_group
begin_mutex_group
fw
2
28 0
29 0
end_mutex_group
begin_mutex_group
fw
2
28 0
30 0
end_mutex_group
begin_mutex_group
fw
2
28 0
31 0
end_mutex_group
begin_mutex_group
fw
2
28 0
32 0
end_mutex_group
begin_mutex_group
fw
2
28 0
33 0
end_mutex_group
begin_mutex_group
fw
2
28 0
34 0
end_mutex_group
begin_mutex_group
fw
2
28 0
35 0
end_mutex_group
begin_mutex_group
fw
2
28 0
36 0
end_mutex_group
begin_mutex_group
fw
2
28 0
37 0
end_mutex_group
begin_mutex_group
fw
2
28 0
39 0
end_mutex_group
begin_mutex_group
fw
2
28 0
40 0
end_mutex_group
begin_mutex_group
fw
2
28 0
41 0
end_mutex_group
begin_mutex_group
fw
2
28 0
42 0
end_mutex_group
begin_mutex_group
fw
2
29 0
30 0
end_mutex_group
begin_mutex_group
fw
2
29 0
31 0
end_mutex_group
begin_mutex_group
fw
2
29 0
32 0
end_mutex_group
begin_mutex_group
fw
2
29 0
33 0
end_mutex_group
begin_mutex_group
fw
2
29 0
34 0
end_mutex_group
begin_mutex_group
fw
2
29 0
35 0
end_mutex_group
begin_mutex_group
fw
2
29 0
36 0
end_mutex_group
begin_mutex_group
fw
2
29 0
37 0
end_mutex_group
begin_mutex_group
fw
2
29 0
39 0
end_mutex_group
begin_mutex_group
fw
2
29 0
40 0
end_mutex_group
begin_mutex_group
fw
2
29 0
41 0
end_mutex_group
begin_mutex_group
fw
2
29 0
42 0
end_mutex_group
begin_mutex_group
fw
2
30 0
31 0
end_mutex_group
begin_mutex_group
fw
2
30 0
32 0
end_mutex_group
begin_mutex_group
fw
2
30 0
33 0
end_mutex_group
begin_mutex_group
fw
2
30 0
34 0
end_mutex_group
begin_mutex_group
fw
2
30 0
35 0
end_mutex_group
begin_mutex_group
fw
2
30 0
36 0
end_mutex_group
begin_mutex_group
fw
2
30 0
37 0
end_mutex_group
begin_mutex_group
fw
2
30 0
39 0
end_mutex_group
begin_mutex_group
fw
2
30 0
40 0
end_mutex_group
begin_mutex_group
fw
2
30 0
41 0
end_mutex_group
begin_mutex_group
fw
2
30 0
42 0
end_mutex_group
begin_mutex_group
fw
2
31 0
32 0
end_mutex_group
begin_mutex_group
fw
2
31 0
33 0
end_mutex_group
begin_mutex_group
fw
2
31 0
34 0
end_mutex_group
begin_mutex_group
fw
2
31 0
35 0
end_mutex_group
begin_mutex_group
fw
2
31 0
36 0
end_mutex_group
begin_mutex_group
fw
2
31 0
37 0
end_mutex_group
begin_mutex_group
fw
2
31 0
39 0
end_mutex_group
begin_mutex_group
fw
2
31 0
40 0
end_mutex_group
begin_mutex_group
fw
2
31 0
41 0
end_mutex_group
begin_mutex_group
fw
2
31 0
42 0
end_mutex_group
begin_mutex_group
fw
2
32 0
33 0
end_mutex_group
begin_mutex_group
fw
2
32 0
34 0
end_mutex_group
begin_mutex_group
fw
2
32 0
35 0
end_mutex_group
begin_mutex_group
fw
2
32 0
36 0
end_mutex_group
begin_mutex_group
fw
2
32 0
37 0
end_mutex_group
begin_mutex_group
fw
2
32 0
39 0
end_mutex_group
begin_mutex_group
fw
2
32 0
40 0
end_mutex_group
begin_mutex_group
fw
2
32 0
41 0
end_mutex_group
begin_mutex_group
fw
2
32 0
42 0
end_mutex_group
begin_mutex_group
fw
2
33 0
34 0
end_mutex_group
begin_mutex_group
fw
2
33 0
35 0
end_mutex_group
begin_mutex_group
fw
2
33 0
36 0
end_mutex_group
begin_mutex_group
fw
2
33 0
37 0
end_mutex_group
begin_mutex_group
fw
2
33 0
39 0
end_mutex_group
begin_mutex_group
fw
2
33 0
40 0
end_mutex_group
begin_mutex_group
fw
2
33 0
41 0
end_mutex_group
begin_mutex_group
fw
2
33 0
42 0
end_mutex_group
begin_mutex_group
fw
2
34 0
35 0
end_mutex_group
begin_mutex_group
fw
2
34 0
36 0
end_mutex_group
begin_mutex_group
fw
2
34 0
37 0
end_mutex_group
begin_mutex_group
fw
2
34 0
39 0
end_mutex_group
begin_mutex_group
fw
2
34 0
40 0
end_mutex_group
begin_mutex_group
fw
2
34 0
41 0
end_mutex_group
begin_mutex_group
fw
2
34 0
42 0
end_mutex_group
begin_mutex_group
fw
2
35 0
36 0
end_mutex_group
begin_mutex_group
fw
2
35 0
37 0
end_mutex_group
begin_mutex_group
fw
2
35 0
39 0
end_mutex_group
begin_mutex_group
fw
2
35 0
40 0
end_mutex_group
begin_mutex_group
fw
2
35 0
41 0
end_mutex_group
begin_mutex_group
fw
2
35 0
42 0
end_mutex_group
begin_mutex_group
fw
2
36 0
37 0
end_mutex_group
begin_mutex_group
fw
2
36 0
39 0
end_mutex_group
begin_mutex_group
fw
2
36 0
40 0
end_mutex_group
begin_mutex_group
fw
2
36 0
41 0
end_mutex_group
begin_mutex_group
fw
2
36 0
42 0
end_mutex_group
begin_mutex_group
fw
2
37 0
39 0
end_mutex_group
begin_mutex_group
fw
2
37 0
40 0
end_mutex_group
begin_mutex_group
fw
2
37 0
41 0
end_mutex_group
begin_mutex_group
fw
2
37 0
42 0
end_mutex_group
begin_mutex_group
fw
2
38 5
50 0
end_mutex_group
begin_mutex_group
fw
2
38 5
54 0
end_mutex_group
begin_mutex_group
fw
2
38 6
52 0
end_mutex_group
begin_mutex_group
fw
2
38 6
56 0
end_mutex_group
begin_mutex_group
fw
2
38 7
51 0
end_mutex_group
begin_mutex_group
fw
2
38 7
55 0
end_mutex_group
begin_mutex_group
fw
2
38 8
53 0
end_mutex_group
begin_mutex_group
fw
2
38 8
57 0
end_mutex_group
begin_mutex_group
fw
2
39 0
40 0
end_mutex_group
begin_mutex_group
fw
2
39 0
41 0
end_mutex_group
begin_mutex_group
fw
2
39 0
42 0
end_mutex_group
begin_mutex_group
fw
2
40 0
41 0
end_mutex_group
begin_mutex_group
fw
2
40 0
42 0
end_mutex_group
begin_mutex_group
fw
2
41 0
42 0
end_mutex_group
begin_mutex_group
fw
2
44 0
45 1
end_mutex_group
begin_mutex_group
fw
2
44 1
45 0
end_mutex_group
begin_mutex_group
fw
2
46 0
47 1
end_mutex_group
begin_mutex_group
fw
2
46 1
47 0
end_mutex_group
begin_mutex_group
fw
2
48 0
49 1
end_mutex_group
begin_mutex_group
fw
2
48 1
49 0
end_mutex_group
begin_mutex_group
fw
2
50 0
54 0
end_mutex_group
begin_mutex_group
fw
2
52 0
56 0
end_mutex_group
begin_state
0
1
1
1
1
1
1
1
0
1
1
1
1
1
1
0
1
1
1
1
1
2
3
0
1
1
1
1
1
1
1
1
1
1
1
1
1
1
0
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
end_state
begin_goal
1
62 0
end_goal
386
begin_operator
close_cabinet_5 
1
24 0
4
1 14 0 7 -1 0
1 15 0 8 -1 0
1 16 0 9 -1 0
0 1 0 1
15
end_operator
begin_operator
close_microwave_0 
1
29 0
5
1 17 0 10 -1 0
1 18 0 11 -1 0
1 19 0 12 -1 0
1 20 0 13 -1 0
0 2 0 1
15
end_operator
begin_operator
goto_cabinet_5_countertop_1 
0
2
0 24 0 1
0 25 -1 0
33
end_operator
begin_operator
goto_cabinet_5_countertop_2 
0
2
0 24 0 1
0 26 -1 0
17
end_operator
begin_operator
goto_cabinet_5_kettle_0 
0
2
0 24 0 1
0 27 -1 0
21
end_operator
begin_operator
goto_cabinet_5_knife_0 
0
2
0 24 0 1
0 28 -1 0
32
end_operator
begin_operator
goto_cabinet_5_microwave_0 
0
2
0 24 0 1
0 29 -1 0
36
end_operator
begin_operator
goto_cabinet_5_pan_0 
0
2
0 24 0 1
0 30 -1 0
2
end_operator
begin_operator
goto_cabinet_5_pot_0 
0
2
0 24 0 1
0 31 -1 0
15
end_operator
begin_operator
goto_cabinet_5_potato_0 
0
2
0 24 0 1
0 32 -1 0
33
end_operator
begin_operator
goto_cabinet_5_potato_1 
0
2
0 24 0 1
0 33 -1 0
20
end_operator
begin_operator
goto_cabinet_5_potatosliced_from_potato_0_1 
1
5 0
2
0 24 0 1
0 34 -1 0
33
end_operator
begin_operator
goto_cabinet_5_potatosliced_from_potato_1_1 
1
6 0
2
0 24 0 1
0 35 -1 0
20
end_operator
begin_operator
goto_cabinet_5_stoveburner_0 
0
2
0 24 0 1
0 36 -1 0
15
end_operator
begin_operator
goto_cabinet_5_stoveburner_1 
0
2
0 24 0 1
0 37 -1 0
18
end_operator
begin_operator
goto_cabinet_5_stoveburner_2 
0
2
0 24 0 1
0 39 -1 0
21
end_operator
begin_operator
goto_cabinet_5_stoveknob_0 
0
2
0 24 0 1
0 40 -1 0
15
end_operator
begin_operator
goto_cabinet_5_stoveknob_1 
0
2
0 24 0 1
0 41 -1 0
18
end_operator
begin_operator
goto_cabinet_5_stoveknob_2 
0
2
0 24 0 1
0 42 -1 0
21
end_operator
begin_operator
goto_countertop_1_cabinet_5 
0
2
0 24 -1 0
0 25 0 1
33
end_operator
begin_operator
goto_countertop_1_countertop_2 
0
2
0 25 0 1
0 26 -1 0
27
end_operator
begin_operator
goto_countertop_1_kettle_0 
0
2
0 25 0 1
0 27 -1 0
13
end_operator
begin_operator
goto_countertop_1_knife_0 
0
2
0 25 0 1
0 28 -1 0
2
end_operator
begin_operator
goto_countertop_1_microwave_0 
0
2
0 25 0 1
0 29 -1 0
5
end_operator
begin_operator
goto_countertop_1_pan_0 
0
2
0 25 0 1
0 30 -1 0
32
end_operator
begin_operator
goto_countertop_1_pot_0 
0
2
0 25 0 1
0 31 -1 0
19
end_operator
begin_operator
goto_countertop_1_potato_0 
0
2
0 25 0 1
0 32 -1 0
2
end_operator
begin_operator
goto_countertop_1_potato_1 
0
2
0 25 0 1
0 33 -1 0
25
end_operator
begin_operator
goto_countertop_1_potatosliced_from_potato_0_1 
1
5 0
2
0 25 0 1
0 34 -1 0
2
end_operator
begin_operator
goto_countertop_1_potatosliced_from_potato_1_1 
1
6 0
2
0 25 0 1
0 35 -1 0
25
end_operator
begin_operator
goto_countertop_1_stoveburner_0 
0
2
0 25 0 1
0 36 -1 0
19
end_operator
begin_operator
goto_countertop_1_stoveburner_1 
0
2
0 25 0 1
0 37 -1 0
16
end_operator
begin_operator
goto_countertop_1_stoveburner_2 
0
2
0 25 0 1
0 39 -1 0
13
end_operator
begin_operator
goto_countertop_1_stoveknob_0 
0
2
0 25 0 1
0 40 -1 0
19
end_operator
begin_operator
goto_countertop_1_stoveknob_1 
0
2
0 25 0 1
0 41 -1 0
16
end_operator
begin_operator
goto_countertop_1_stoveknob_2 
0
2
0 25 0 1
0 42 -1 0
13
end_operator
begin_operator
goto_countertop_2_cabinet_5 
0
2
0 24 -1 0
0 26 0 1
17
end_operator
begin_operator
goto_countertop_2_countertop_1 
0
2
0 25 -1 0
0 26 0 1
27
end_operator
begin_operator
goto_countertop_2_kettle_0 
0
2
0 26 0 1
0 27 -1 0
18
end_operator
begin_operator
goto_countertop_2_knife_0 
0
2
0 26 0 1
0 28 -1 0
26
end_operator
begin_operator
goto_countertop_2_microwave_0 
0
2
0 26 0 1
0 29 -1 0
30
end_operator
begin_operator
goto_countertop_2_pan_0 
0
2
0 26 0 1
0 30 -1 0
16
end_operator
begin_operator
goto_countertop_2_pot_0 
0
2
0 26 0 1
0 31 -1 0
15
end_operator
begin_operator
goto_countertop_2_potato_0 
0
2
0 26 0 1
0 32 -1 0
27
end_operator
begin_operator
goto_countertop_2_potato_1 
0
2
0 26 0 1
0 33 -1 0
4
end_operator
begin_operator
goto_countertop_2_potatosliced_from_potato_0_1 
1
5 0
2
0 26 0 1
0 34 -1 0
27
end_operator
begin_operator
goto_countertop_2_potatosliced_from_potato_1_1 
1
6 0
2
0 26 0 1
0 35 -1 0
4
end_operator
begin_operator
goto_countertop_2_stoveburner_0 
0
2
0 26 0 1
0 36 -1 0
15
end_operator
begin_operator
goto_countertop_2_stoveburner_1 
0
2
0 26 0 1
0 37 -1 0
16
end_operator
begin_operator
goto_countertop_2_stoveburner_2 
0
2
0 26 0 1
0 39 -1 0
18
end_operator
begin_operator
goto_countertop_2_stoveknob_0 
0
2
0 26 0 1
0 40 -1 0
11
end_operator
begin_operator
goto_countertop_2_stoveknob_1 
0
2
0 26 0 1
0 41 -1 0
13
end_operator
begin_operator
goto_countertop_2_stoveknob_2 
0
2
0 26 0 1
0 42 -1 0
15
end_operator
begin_operator
goto_kettle_0_cabinet_5 
0
2
0 24 -1 0
0 27 0 1
21
end_operator
begin_operator
goto_kettle_0_countertop_1 
0
2
0 25 -1 0
0 27 0 1
13
end_operator
begin_operator
goto_kettle_0_countertop_2 
0
2
0 26 -1 0
0 27 0 1
18
end_operator
begin_operator
goto_kettle_0_knife_0 
0
2
0 27 0 1
0 28 -1 0
12
end_operator
begin_operator
goto_kettle_0_microwave_0 
0
2
0 27 0 1
0 29 -1 0
16
end_operator
begin_operator
goto_kettle_0_pan_0 
0
2
0 27 0 1
0 30 -1 0
20
end_operator
begin_operator
goto_kettle_0_pot_0 
0
2
0 27 0 1
0 31 -1 0
7
end_operator
begin_operator
goto_kettle_0_potato_0 
0
2
0 27 0 1
0 32 -1 0
14
end_operator
begin_operator
goto_kettle_0_potato_1 
0
2
0 27 0 1
0 33 -1 0
17
end_operator
begin_operator
goto_kettle_0_potatosliced_from_potato_0_1 
1
5 0
2
0 27 0 1
0 34 -1 0
14
end_operator
begin_operator
goto_kettle_0_potatosliced_from_potato_1_1 
1
6 0
2
0 27 0 1
0 35 -1 0
17
end_operator
begin_operator
goto_kettle_0_stoveburner_0 
0
2
0 27 0 1
0 36 -1 0
7
end_operator
begin_operator
goto_kettle_0_stoveburner_1 
0
2
0 27 0 1
0 37 -1 0
4
end_operator
begin_operator
goto_kettle_0_stoveburner_2 
0
2
0 27 0 1
0 39 -1 0
1
end_operator
begin_operator
goto_kettle_0_stoveknob_0 
0
2
0 27 0 1
0 40 -1 0
8
end_operator
begin_operator
goto_kettle_0_stoveknob_1 
0
2
0 27 0 1
0 41 -1 0
6
end_operator
begin_operator
goto_kettle_0_stoveknob_2 
0
2
0 27 0 1
0 42 -1 0
5
end_operator
begin_operator
goto_knife_0_cabinet_5 
0
2
0 24 -1 0
0 28 0 1
32
end_operator
begin_operator
goto_knife_0_countertop_1 
0
2
0 25 -1 0
0 28 0 1
2
end_operator
begin_operator
goto_knife_0_countertop_2 
0
2
0 26 -1 0
0 28 0 1
26
end_operator
begin_operator
goto_knife_0_kettle_0 
0
2
0 27 -1 0
0 28 0 1
12
end_operator
begin_operator
goto_knife_0_microwave_0 
0
2
0 28 0 1
0 29 -1 0
6
end_operator
begin_operator
goto_knife_0_pan_0 
0
2
0 28 0 1
0 30 -1 0
31
end_operator
begin_operator
goto_knife_0_pot_0 
0
2
0 28 0 1
0 31 -1 0
18
end_operator
begin_operator
goto_knife_0_potato_0 
0
2
0 28 0 1
0 32 -1 0
2
end_operator
begin_operator
goto_knife_0_potato_1 
0
2
0 28 0 1
0 33 -1 0
24
end_operator
begin_operator
goto_knife_0_potatosliced_from_potato_0_1 
1
5 0
2
0 28 0 1
0 34 -1 0
2
end_operator
begin_operator
goto_knife_0_potatosliced_from_potato_1_1 
1
6 0
2
0 28 0 1
0 35 -1 0
24
end_operator
begin_operator
goto_knife_0_stoveburner_0 
0
2
0 28 0 1
0 36 -1 0
18
end_operator
begin_operator
goto_knife_0_stoveburner_1 
0
2
0 28 0 1
0 37 -1 0
15
end_operator
begin_operator
goto_knife_0_stoveburner_2 
0
2
0 28 0 1
0 39 -1 0
12
end_operator
begin_operator
goto_knife_0_stoveknob_0 
0
2
0 28 0 1
0 40 -1 0
18
end_operator
begin_operator
goto_knife_0_stoveknob_1 
0
2
0 28 0 1
0 41 -1 0
15
end_operator
begin_operator
goto_knife_0_stoveknob_2 
0
2
0 28 0 1
0 42 -1 0
12
end_operator
begin_operator
goto_microwave_0_cabinet_5 
0
2
0 24 -1 0
0 29 0 1
36
end_operator
begin_operator
goto_microwave_0_countertop_1 
0
2
0 25 -1 0
0 29 0 1
5
end_operator
begin_operator
goto_microwave_0_countertop_2 
0
2
0 26 -1 0
0 29 0 1
30
end_operator
begin_operator
goto_microwave_0_kettle_0 
0
2
0 27 -1 0
0 29 0 1
16
end_operator
begin_operator
goto_microwave_0_knife_0 
0
2
0 28 -1 0
0 29 0 1
6
end_operator
begin_operator
goto_microwave_0_pan_0 
0
2
0 29 0 1
0 30 -1 0
35
end_operator
begin_operator
goto_microwave_0_pot_0 
0
2
0 29 0 1
0 31 -1 0
22
end_operator
begin_operator
goto_microwave_0_potato_0 
0
2
0 29 0 1
0 32 -1 0
4
end_operator
begin_operator
goto_microwave_0_potato_1 
0
2
0 29 0 1
0 33 -1 0
28
end_operator
begin_operator
goto_microwave_0_potatosliced_from_potato_0_1 
1
5 0
2
0 29 0 1
0 34 -1 0
4
end_operator
begin_operator
goto_microwave_0_potatosliced_from_potato_1_1 
1
6 0
2
0 29 0 1
0 35 -1 0
28
end_operator
begin_operator
goto_microwave_0_stoveburner_0 
0
2
0 29 0 1
0 36 -1 0
22
end_operator
begin_operator
goto_microwave_0_stoveburner_1 
0
2
0 29 0 1
0 37 -1 0
19
end_operator
begin_operator
goto_microwave_0_stoveburner_2 
0
2
0 29 0 1
0 39 -1 0
16
end_operator
begin_operator
goto_microwave_0_stoveknob_0 
0
2
0 29 0 1
0 40 -1 0
23
end_operator
begin_operator
goto_microwave_0_stoveknob_1 
0
2
0 29 0 1
0 41 -1 0
20
end_operator
begin_operator
goto_microwave_0_stoveknob_2 
0
2
0 29 0 1
0 42 -1 0
17
end_operator
begin_operator
goto_pan_0_cabinet_5 
0
2
0 24 -1 0
0 30 0 1
2
end_operator
begin_operator
goto_pan_0_countertop_1 
0
2
0 25 -1 0
0 30 0 1
32
end_operator
begin_operator
goto_pan_0_countertop_2 
0
2
0 26 -1 0
0 30 0 1
16
end_operator
begin_operator
goto_pan_0_kettle_0 
0
2
0 27 -1 0
0 30 0 1
20
end_operator
begin_operator
goto_pan_0_knife_0 
0
2
0 28 -1 0
0 30 0 1
31
end_operator
begin_operator
goto_pan_0_microwave_0 
0
2
0 29 -1 0
0 30 0 1
35
end_operator
begin_operator
goto_pan_0_pot_0 
0
2
0 30 0 1
0 31 -1 0
14
end_operator
begin_operator
goto_pan_0_potato_0 
0
2
0 30 0 1
0 32 -1 0
32
end_operator
begin_operator
goto_pan_0_potato_1 
0
2
0 30 0 1
0 33 -1 0
19
end_operator
begin_operator
goto_pan_0_potatosliced_from_potato_0_1 
1
5 0
2
0 30 0 1
0 34 -1 0
32
end_operator
begin_operator
goto_pan_0_potatosliced_from_potato_1_1 
1
6 0
2
0 30 0 1
0 35 -1 0
19
end_operator
begin_operator
goto_pan_0_stoveburner_0 
0
2
0 30 0 1
0 36 -1 0
14
end_operator
begin_operator
goto_pan_0_stoveburner_1 
0
2
0 30 0 1
0 37 -1 0
17
end_operator
begin_operator
goto_pan_0_stoveburner_2 
0
2
0 30 0 1
0 39 -1 0
20
end_operator
begin_operator
goto_pan_0_stoveknob_0 
0
2
0 30 0 1
0 40 -1 0
14
end_operator
begin_operator
goto_pan_0_stoveknob_1 
0
2
0 30 0 1
0 41 -1 0
17
end_operator
begin_operator
goto_pan_0_stoveknob_2 
0
2
0 30 0 1
0 42 -1 0
20
end_operator
begin_operator
goto_pot_0_cabinet_5 
0
2
0 24 -1 0
0 31 0 1
15
end_operator
begin_operator
goto_pot_0_countertop_1 
0
2
0 25 -1 0
0 31 0 1
19
end_operator
begin_operator
goto_pot_0_countertop_2 
0
2
0 26 -1 0
0 31 0 1
15
end_operator
begin_operator
goto_pot_0_kettle_0 
0
2
0 27 -1 0
0 31 0 1
7
end_operator
begin_operator
goto_pot_0_knife_0 
0
2
0 28 -1 0
0 31 0 1
18
end_operator
begin_operator
goto_pot_0_microwave_0 
0
2
0 29 -1 0
0 31 0 1
22
end_operator
begin_operator
goto_pot_0_pan_0 
0
2
0 30 -1 0
0 31 0 1
14
end_operator
begin_operator
goto_pot_0_potato_0 
0
2
0 31 0 1
0 32 -1 0
20
end_operator
begin_operator
goto_pot_0_potato_1 
0
2
0 31 0 1
0 33 -1 0
16
end_operator
begin_operator
goto_pot_0_potatosliced_from_potato_0_1 
1
5 0
2
0 31 0 1
0 34 -1 0
20
end_operator
begin_operator
goto_pot_0_potatosliced_from_potato_1_1 
1
6 0
2
0 31 0 1
0 35 -1 0
16
end_operator
begin_operator
goto_pot_0_stoveburner_0 
0
2
0 31 0 1
0 36 -1 0
1
end_operator
begin_operator
goto_pot_0_stoveburner_1 
0
2
0 31 0 1
0 37 -1 0
4
end_operator
begin_operator
goto_pot_0_stoveburner_2 
0
2
0 31 0 1
0 39 -1 0
7
end_operator
begin_operator
goto_pot_0_stoveknob_0 
0
2
0 31 0 1
0 40 -1 0
5
end_operator
begin_operator
goto_pot_0_stoveknob_1 
0
2
0 31 0 1
0 41 -1 0
6
end_operator
begin_operator
goto_pot_0_stoveknob_2 
0
2
0 31 0 1
0 42 -1 0
8
end_operator
begin_operator
goto_potato_0_cabinet_5 
0
2
0 24 -1 0
0 32 0 1
33
end_operator
begin_operator
goto_potato_0_countertop_1 
0
2
0 25 -1 0
0 32 0 1
2
end_operator
begin_operator
goto_potato_0_countertop_2 
0
2
0 26 -1 0
0 32 0 1
27
end_operator
begin_operator
goto_potato_0_kettle_0 
0
2
0 27 -1 0
0 32 0 1
14
end_operator
begin_operator
goto_potato_0_knife_0 
0
2
0 28 -1 0
0 32 0 1
2
end_operator
begin_operator
goto_potato_0_microwave_0 
0
2
0 29 -1 0
0 32 0 1
4
end_operator
begin_operator
goto_potato_0_pan_0 
0
2
0 30 -1 0
0 32 0 1
32
end_operator
begin_operator
goto_potato_0_pot_0 
0
2
0 31 -1 0
0 32 0 1
20
end_operator
begin_operator
goto_potato_0_potato_1 
0
2
0 32 0 1
0 33 -1 0
25
end_operator
begin_operator
goto_potato_0_potatosliced_from_potato_0_1 
1
5 0
2
0 32 0 1
0 34 -1 0
1
end_operator
begin_operator
goto_potato_0_potatosliced_from_potato_1_1 
1
6 0
2
0 32 0 1
0 35 -1 0
25
end_operator
begin_operator
goto_potato_0_stoveburner_0 
0
2
0 32 0 1
0 36 -1 0
20
end_operator
begin_operator
goto_potato_0_stoveburner_1 
0
2
0 32 0 1
0 37 -1 0
17
end_operator
begin_operator
goto_potato_0_stoveburner_2 
0
2
0 32 0 1
0 39 -1 0
14
end_operator
begin_operator
goto_potato_0_stoveknob_0 
0
2
0 32 0 1
0 40 -1 0
20
end_operator
begin_operator
goto_potato_0_stoveknob_1 
0
2
0 32 0 1
0 41 -1 0
17
end_operator
begin_operator
goto_potato_0_stoveknob_2 
0
2
0 32 0 1
0 42 -1 0
14
end_operator
begin_operator
goto_potato_1_cabinet_5 
0
2
0 24 -1 0
0 33 0 1
20
end_operator
begin_operator
goto_potato_1_countertop_1 
0
2
0 25 -1 0
0 33 0 1
25
end_operator
begin_operator
goto_potato_1_countertop_2 
0
2
0 26 -1 0
0 33 0 1
4
end_operator
begin_operator
goto_potato_1_kettle_0 
0
2
0 27 -1 0
0 33 0 1
17
end_operator
begin_operator
goto_potato_1_knife_0 
0
2
0 28 -1 0
0 33 0 1
24
end_operator
begin_operator
goto_potato_1_microwave_0 
0
2
0 29 -1 0
0 33 0 1
28
end_operator
begin_operator
goto_potato_1_pan_0 
0
2
0 30 -1 0
0 33 0 1
19
end_operator
begin_operator
goto_potato_1_pot_0 
0
2
0 31 -1 0
0 33 0 1
16
end_operator
begin_operator
goto_potato_1_potato_0 
0
2
0 32 -1 0
0 33 0 1
25
end_operator
begin_operator
goto_potato_1_potatosliced_from_potato_0_1 
1
5 0
2
0 33 0 1
0 34 -1 0
25
end_operator
begin_operator
goto_potato_1_potatosliced_from_potato_1_1 
1
6 0
2
0 33 0 1
0 35 -1 0
1
end_operator
begin_operator
goto_potato_1_stoveburner_0 
0
2
0 33 0 1
0 36 -1 0
16
end_operator
begin_operator
goto_potato_1_stoveburner_1 
0
2
0 33 0 1
0 37 -1 0
16
end_operator
begin_operator
goto_potato_1_stoveburner_2 
0
2
0 33 0 1
0 39 -1 0
17
end_operator
begin_operator
goto_potato_1_stoveknob_0 
0
2
0 33 0 1
0 40 -1 0
12
end_operator
begin_operator
goto_potato_1_stoveknob_1 
0
2
0 33 0 1
0 41 -1 0
13
end_operator
begin_operator
goto_potato_1_stoveknob_2 
0
2
0 33 0 1
0 42 -1 0
14
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_cabinet_5 
0
2
0 24 -1 0
0 34 0 1
33
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_countertop_1 
0
2
0 25 -1 0
0 34 0 1
2
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_countertop_2 
0
2
0 26 -1 0
0 34 0 1
27
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_kettle_0 
0
2
0 27 -1 0
0 34 0 1
14
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_knife_0 
0
2
0 28 -1 0
0 34 0 1
2
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_microwave_0 
0
2
0 29 -1 0
0 34 0 1
4
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_pan_0 
0
2
0 30 -1 0
0 34 0 1
32
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_pot_0 
0
2
0 31 -1 0
0 34 0 1
20
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_potato_0 
0
2
0 32 -1 0
0 34 0 1
1
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_potato_1 
0
2
0 33 -1 0
0 34 0 1
25
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_potatosliced_from_potato_1_1 
1
6 0
2
0 34 0 1
0 35 -1 0
25
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_stoveburner_0 
0
2
0 34 0 1
0 36 -1 0
20
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_stoveburner_1 
0
2
0 34 0 1
0 37 -1 0
17
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_stoveburner_2 
0
2
0 34 0 1
0 39 -1 0
14
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_stoveknob_0 
0
2
0 34 0 1
0 40 -1 0
20
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_stoveknob_1 
0
2
0 34 0 1
0 41 -1 0
17
end_operator
begin_operator
goto_potatosliced_from_potato_0_1_stoveknob_2 
0
2
0 34 0 1
0 42 -1 0
14
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_cabinet_5 
0
2
0 24 -1 0
0 35 0 1
20
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_countertop_1 
0
2
0 25 -1 0
0 35 0 1
25
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_countertop_2 
0
2
0 26 -1 0
0 35 0 1
4
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_kettle_0 
0
2
0 27 -1 0
0 35 0 1
17
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_knife_0 
0
2
0 28 -1 0
0 35 0 1
24
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_microwave_0 
0
2
0 29 -1 0
0 35 0 1
28
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_pan_0 
0
2
0 30 -1 0
0 35 0 1
19
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_pot_0 
0
2
0 31 -1 0
0 35 0 1
16
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_potato_0 
0
2
0 32 -1 0
0 35 0 1
25
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_potato_1 
0
2
0 33 -1 0
0 35 0 1
1
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_potatosliced_from_potato_0_1 
1
5 0
2
0 34 -1 0
0 35 0 1
25
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_stoveburner_0 
0
2
0 35 0 1
0 36 -1 0
16
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_stoveburner_1 
0
2
0 35 0 1
0 37 -1 0
16
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_stoveburner_2 
0
2
0 35 0 1
0 39 -1 0
17
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_stoveknob_0 
0
2
0 35 0 1
0 40 -1 0
12
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_stoveknob_1 
0
2
0 35 0 1
0 41 -1 0
13
end_operator
begin_operator
goto_potatosliced_from_potato_1_1_stoveknob_2 
0
2
0 35 0 1
0 42 -1 0
14
end_operator
begin_operator
goto_start_cabinet_5 
0
2
0 24 -1 0
0 0 0 1
45
end_operator
begin_operator
goto_start_countertop_1 
0
2
0 25 -1 0
0 0 0 1
34
end_operator
begin_operator
goto_start_countertop_2 
0
2
0 26 -1 0
0 0 0 1
29
end_operator
begin_operator
goto_start_kettle_0 
0
2
0 27 -1 0
0 0 0 1
35
end_operator
begin_operator
goto_start_knife_0 
0
2
0 28 -1 0
0 0 0 1
34
end_operator
begin_operator
goto_start_microwave_0 
0
2
0 29 -1 0
0 0 0 1
35
end_operator
begin_operator
goto_start_pan_0 
0
2
0 30 -1 0
0 0 0 1
44
end_operator
begin_operator
goto_start_pot_0 
0
2
0 31 -1 0
0 0 0 1
37
end_operator
begin_operator
goto_start_potato_0 
0
2
0 32 -1 0
0 0 0 1
34
end_operator
begin_operator
goto_start_potato_1 
0
2
0 33 -1 0
0 0 0 1
26
end_operator
begin_operator
goto_start_stoveburner_0 
0
2
0 0 0 1
0 36 -1 0
37
end_operator
begin_operator
goto_start_stoveburner_1 
0
2
0 0 0 1
0 37 -1 0
36
end_operator
begin_operator
goto_start_stoveburner_2 
0
2
0 0 0 1
0 39 -1 0
35
end_operator
begin_operator
goto_start_stoveknob_0 
0
2
0 0 0 1
0 40 -1 0
34
end_operator
begin_operator
goto_start_stoveknob_1 
0
2
0 0 0 1
0 41 -1 0
33
end_operator
begin_operator
goto_start_stoveknob_2 
0
2
0 0 0 1
0 42 -1 0
32
end_operator
begin_operator
goto_stoveburner_0_cabinet_5 
0
2
0 24 -1 0
0 36 0 1
15
end_operator
begin_operator
goto_stoveburner_0_countertop_1 
0
2
0 25 -1 0
0 36 0 1
19
end_operator
begin_operator
goto_stoveburner_0_countertop_2 
0
2
0 26 -1 0
0 36 0 1
15
end_operator
begin_operator
goto_stoveburner_0_kettle_0 
0
2
0 27 -1 0
0 36 0 1
7
end_operator
begin_operator
goto_stoveburner_0_knife_0 
0
2
0 28 -1 0
0 36 0 1
18
end_operator
begin_operator
goto_stoveburner_0_microwave_0 
0
2
0 29 -1 0
0 36 0 1
22
end_operator
begin_operator
goto_stoveburner_0_pan_0 
0
2
0 30 -1 0
0 36 0 1
14
end_operator
begin_operator
goto_stoveburner_0_pot_0 
0
2
0 31 -1 0
0 36 0 1
1
end_operator
begin_operator
goto_stoveburner_0_potato_0 
0
2
0 32 -1 0
0 36 0 1
20
end_operator
begin_operator
goto_stoveburner_0_potato_1 
0
2
0 33 -1 0
0 36 0 1
16
end_operator
begin_operator
goto_stoveburner_0_potatosliced_from_potato_0_1 
1
5 0
2
0 34 -1 0
0 36 0 1
20
end_operator
begin_operator
goto_stoveburner_0_potatosliced_from_potato_1_1 
1
6 0
2
0 35 -1 0
0 36 0 1
16
end_operator
begin_operator
goto_stoveburner_0_stoveburner_1 
0
2
0 36 0 1
0 37 -1 0
4
end_operator
begin_operator
goto_stoveburner_0_stoveburner_2 
0
2
0 36 0 1
0 39 -1 0
7
end_operator
begin_operator
goto_stoveburner_0_stoveknob_0 
0
2
0 36 0 1
0 40 -1 0
5
end_operator
begin_operator
goto_stoveburner_0_stoveknob_1 
0
2
0 36 0 1
0 41 -1 0
6
end_operator
begin_operator
goto_stoveburner_0_stoveknob_2 
0
2
0 36 0 1
0 42 -1 0
8
end_operator
begin_operator
goto_stoveburner_1_cabinet_5 
0
2
0 24 -1 0
0 37 0 1
18
end_operator
begin_operator
goto_stoveburner_1_countertop_1 
0
2
0 25 -1 0
0 37 0 1
16
end_operator
begin_operator
goto_stoveburner_1_countertop_2 
0
2
0 26 -1 0
0 37 0 1
16
end_operator
begin_operator
goto_stoveburner_1_kettle_0 
0
2
0 27 -1 0
0 37 0 1
4
end_operator
begin_operator
goto_stoveburner_1_knife_0 
0
2
0 28 -1 0
0 37 0 1
15
end_operator
begin_operator
goto_stoveburner_1_microwave_0 
0
2
0 29 -1 0
0 37 0 1
19
end_operator
begin_operator
goto_stoveburner_1_pan_0 
0
2
0 30 -1 0
0 37 0 1
17
end_operator
begin_operator
goto_stoveburner_1_pot_0 
0
2
0 31 -1 0
0 37 0 1
4
end_operator
begin_operator
goto_stoveburner_1_potato_0 
0
2
0 32 -1 0
0 37 0 1
17
end_operator
begin_operator
goto_stoveburner_1_potato_1 
0
2
0 33 -1 0
0 37 0 1
16
end_operator
begin_operator
goto_stoveburner_1_potatosliced_from_potato_0_1 
1
5 0
2
0 34 -1 0
0 37 0 1
17
end_operator
begin_operator
goto_stoveburner_1_potatosliced_from_potato_1_1 
1
6 0
2
0 35 -1 0
0 37 0 1
16
end_operator
begin_operator
goto_stoveburner_1_stoveburner_0 
0
2
0 36 -1 0
0 37 0 1
4
end_operator
begin_operator
goto_stoveburner_1_stoveburner_2 
0
2
0 37 0 1
0 39 -1 0
4
end_operator
begin_operator
goto_stoveburner_1_stoveknob_0 
0
2
0 37 0 1
0 40 -1 0
6
end_operator
begin_operator
goto_stoveburner_1_stoveknob_1 
0
2
0 37 0 1
0 41 -1 0
5
end_operator
begin_operator
goto_stoveburner_1_stoveknob_2 
0
2
0 37 0 1
0 42 -1 0
6
end_operator
begin_operator
goto_stoveburner_2_cabinet_5 
0
2
0 24 -1 0
0 39 0 1
21
end_operator
begin_operator
goto_stoveburner_2_countertop_1 
0
2
0 25 -1 0
0 39 0 1
13
end_operator
begin_operator
goto_stoveburner_2_countertop_2 
0
2
0 26 -1 0
0 39 0 1
18
end_operator
begin_operator
goto_stoveburner_2_kettle_0 
0
2
0 27 -1 0
0 39 0 1
1
end_operator
begin_operator
goto_stoveburner_2_knife_0 
0
2
0 28 -1 0
0 39 0 1
12
end_operator
begin_operator
goto_stoveburner_2_microwave_0 
0
2
0 29 -1 0
0 39 0 1
16
end_operator
begin_operator
goto_stoveburner_2_pan_0 
0
2
0 30 -1 0
0 39 0 1
20
end_operator
begin_operator
goto_stoveburner_2_pot_0 
0
2
0 31 -1 0
0 39 0 1
7
end_operator
begin_operator
goto_stoveburner_2_potato_0 
0
2
0 32 -1 0
0 39 0 1
14
end_operator
begin_operator
goto_stoveburner_2_potato_1 
0
2
0 33 -1 0
0 39 0 1
17
end_operator
begin_operator
goto_stoveburner_2_potatosliced_from_potato_0_1 
1
5 0
2
0 34 -1 0
0 39 0 1
14
end_operator
begin_operator
goto_stoveburner_2_potatosliced_from_potato_1_1 
1
6 0
2
0 35 -1 0
0 39 0 1
17
end_operator
begin_operator
goto_stoveburner_2_stoveburner_0 
0
2
0 36 -1 0
0 39 0 1
7
end_operator
begin_operator
goto_stoveburner_2_stoveburner_1 
0
2
0 37 -1 0
0 39 0 1
4
end_operator
begin_operator
goto_stoveburner_2_stoveknob_0 
0
2
0 39 0 1
0 40 -1 0
8
end_operator
begin_operator
goto_stoveburner_2_stoveknob_1 
0
2
0 39 0 1
0 41 -1 0
6
end_operator
begin_operator
goto_stoveburner_2_stoveknob_2 
0
2
0 39 0 1
0 42 -1 0
5
end_operator
begin_operator
goto_stoveknob_0_cabinet_5 
0
2
0 24 -1 0
0 40 0 1
15
end_operator
begin_operator
goto_stoveknob_0_countertop_1 
0
2
0 25 -1 0
0 40 0 1
19
end_operator
begin_operator
goto_stoveknob_0_countertop_2 
0
2
0 26 -1 0
0 40 0 1
11
end_operator
begin_operator
goto_stoveknob_0_kettle_0 
0
2
0 27 -1 0
0 40 0 1
8
end_operator
begin_operator
goto_stoveknob_0_knife_0 
0
2
0 28 -1 0
0 40 0 1
18
end_operator
begin_operator
goto_stoveknob_0_microwave_0 
0
2
0 29 -1 0
0 40 0 1
23
end_operator
begin_operator
goto_stoveknob_0_pan_0 
0
2
0 30 -1 0
0 40 0 1
14
end_operator
begin_operator
goto_stoveknob_0_pot_0 
0
2
0 31 -1 0
0 40 0 1
5
end_operator
begin_operator
goto_stoveknob_0_potato_0 
0
2
0 32 -1 0
0 40 0 1
20
end_operator
begin_operator
goto_stoveknob_0_potato_1 
0
2
0 33 -1 0
0 40 0 1
12
end_operator
begin_operator
goto_stoveknob_0_potatosliced_from_potato_0_1 
1
5 0
2
0 34 -1 0
0 40 0 1
20
end_operator
begin_operator
goto_stoveknob_0_potatosliced_from_potato_1_1 
1
6 0
2
0 35 -1 0
0 40 0 1
12
end_operator
begin_operator
goto_stoveknob_0_stoveburner_0 
0
2
0 36 -1 0
0 40 0 1
5
end_operator
begin_operator
goto_stoveknob_0_stoveburner_1 
0
2
0 37 -1 0
0 40 0 1
6
end_operator
begin_operator
goto_stoveknob_0_stoveburner_2 
0
2
0 39 -1 0
0 40 0 1
8
end_operator
begin_operator
goto_stoveknob_0_stoveknob_1 
0
2
0 40 0 1
0 41 -1 0
4
end_operator
begin_operator
goto_stoveknob_0_stoveknob_2 
0
2
0 40 0 1
0 42 -1 0
7
end_operator
begin_operator
goto_stoveknob_1_cabinet_5 
0
2
0 24 -1 0
0 41 0 1
18
end_operator
begin_operator
goto_stoveknob_1_countertop_1 
0
2
0 25 -1 0
0 41 0 1
16
end_operator
begin_operator
goto_stoveknob_1_countertop_2 
0
2
0 26 -1 0
0 41 0 1
13
end_operator
begin_operator
goto_stoveknob_1_kettle_0 
0
2
0 27 -1 0
0 41 0 1
6
end_operator
begin_operator
goto_stoveknob_1_knife_0 
0
2
0 28 -1 0
0 41 0 1
15
end_operator
begin_operator
goto_stoveknob_1_microwave_0 
0
2
0 29 -1 0
0 41 0 1
20
end_operator
begin_operator
goto_stoveknob_1_pan_0 
0
2
0 30 -1 0
0 41 0 1
17
end_operator
begin_operator
goto_stoveknob_1_pot_0 
0
2
0 31 -1 0
0 41 0 1
6
end_operator
begin_operator
goto_stoveknob_1_potato_0 
0
2
0 32 -1 0
0 41 0 1
17
end_operator
begin_operator
goto_stoveknob_1_potato_1 
0
2
0 33 -1 0
0 41 0 1
13
end_operator
begin_operator
goto_stoveknob_1_potatosliced_from_potato_0_1 
1
5 0
2
0 34 -1 0
0 41 0 1
17
end_operator
begin_operator
goto_stoveknob_1_potatosliced_from_potato_1_1 
1
6 0
2
0 35 -1 0
0 41 0 1
13
end_operator
begin_operator
goto_stoveknob_1_stoveburner_0 
0
2
0 36 -1 0
0 41 0 1
6
end_operator
begin_operator
goto_stoveknob_1_stoveburner_1 
0
2
0 37 -1 0
0 41 0 1
5
end_operator
begin_operator
goto_stoveknob_1_stoveburner_2 
0
2
0 39 -1 0
0 41 0 1
6
end_operator
begin_operator
goto_stoveknob_1_stoveknob_0 
0
2
0 40 -1 0
0 41 0 1
4
end_operator
begin_operator
goto_stoveknob_1_stoveknob_2 
0
2
0 41 0 1
0 42 -1 0
4
end_operator
begin_operator
goto_stoveknob_2_cabinet_5 
0
2
0 24 -1 0
0 42 0 1
21
end_operator
begin_operator
goto_stoveknob_2_countertop_1 
0
2
0 25 -1 0
0 42 0 1
13
end_operator
begin_operator
goto_stoveknob_2_countertop_2 
0
2
0 26 -1 0
0 42 0 1
15
end_operator
begin_operator
goto_stoveknob_2_kettle_0 
0
2
0 27 -1 0
0 42 0 1
5
end_operator
begin_operator
goto_stoveknob_2_knife_0 
0
2
0 28 -1 0
0 42 0 1
12
end_operator
begin_operator
goto_stoveknob_2_microwave_0 
0
2
0 29 -1 0
0 42 0 1
17
end_operator
begin_operator
goto_stoveknob_2_pan_0 
0
2
0 30 -1 0
0 42 0 1
20
end_operator
begin_operator
goto_stoveknob_2_pot_0 
0
2
0 31 -1 0
0 42 0 1
8
end_operator
begin_operator
goto_stoveknob_2_potato_0 
0
2
0 32 -1 0
0 42 0 1
14
end_operator
begin_operator
goto_stoveknob_2_potato_1 
0
2
0 33 -1 0
0 42 0 1
14
end_operator
begin_operator
goto_stoveknob_2_potatosliced_from_potato_0_1 
1
5 0
2
0 34 -1 0
0 42 0 1
14
end_operator
begin_operator
goto_stoveknob_2_potatosliced_from_potato_1_1 
1
6 0
2
0 35 -1 0
0 42 0 1
14
end_operator
begin_operator
goto_stoveknob_2_stoveburner_0 
0
2
0 36 -1 0
0 42 0 1
8
end_operator
begin_operator
goto_stoveknob_2_stoveburner_1 
0
2
0 37 -1 0
0 42 0 1
6
end_operator
begin_operator
goto_stoveknob_2_stoveburner_2 
0
2
0 39 -1 0
0 42 0 1
5
end_operator
begin_operator
goto_stoveknob_2_stoveknob_0 
0
2
0 40 -1 0
0 42 0 1
7
end_operator
begin_operator
goto_stoveknob_2_stoveknob_1 
0
2
0 41 -1 0
0 42 0 1
4
end_operator
begin_operator
open_cabinet_5 
1
24 0
4
1 14 0 7 -1 1
1 15 0 8 -1 1
1 16 0 9 -1 1
0 1 1 0
15
end_operator
begin_operator
open_microwave_0 
1
29 0
6
1 17 0 10 -1 1
1 18 0 11 -1 1
1 19 0 12 -1 1
1 20 0 13 -1 1
0 2 1 0
0 43 -1 1
15
end_operator
begin_operator
pickup_kettle_0 
2
7 1
27 0
5
0 38 0 1
0 14 -1 1
1 21 0 21 -1 3
1 22 0 22 -1 3
1 23 0 23 -1 3
15
end_operator
begin_operator
pickup_knife_0 
1
28 0
1
0 38 0 2
15
end_operator
begin_operator
pickup_pan_0 
2
8 1
30 0
6
0 38 0 3
0 58 -1 1
1 21 1 21 -1 3
1 22 1 22 -1 3
1 23 1 23 -1 3
0 15 -1 1
15
end_operator
begin_operator
pickup_pot_0 
2
9 1
31 0
6
0 38 0 4
0 59 -1 1
1 21 2 21 -1 3
1 22 2 22 -1 3
1 23 2 23 -1 3
0 16 -1 1
15
end_operator
begin_operator
pickup_potato_0 
2
10 1
32 0
4
0 38 0 5
0 17 -1 1
0 54 -1 1
0 50 -1 1
15
end_operator
begin_operator
pickup_potato_1 
2
11 1
33 0
4
0 38 0 6
0 18 -1 1
0 56 -1 1
0 52 -1 1
15
end_operator
begin_operator
pickup_potatosliced_from_potato_0_1 
2
12 1
34 0
4
0 38 0 7
0 19 -1 1
0 55 -1 1
0 51 -1 1
15
end_operator
begin_operator
pickup_potatosliced_from_potato_1_1 
2
13 1
35 0
4
0 38 0 8
0 20 -1 1
0 57 -1 1
0 53 -1 1
15
end_operator
begin_operator
place_kettle_0_cabinet_5 
2
1 0
24 0
2
0 38 1 0
0 14 -1 0
15
end_operator
begin_operator
place_kettle_0_countertop_1 
1
25 0
1
0 38 1 0
15
end_operator
begin_operator
place_kettle_0_countertop_2 
1
26 0
1
0 38 1 0
15
end_operator
begin_operator
place_kettle_0_stoveburner_0 
1
36 0
2
0 38 1 0
0 21 3 0
15
end_operator
begin_operator
place_kettle_0_stoveburner_1 
1
37 0
2
0 38 1 0
0 22 3 0
15
end_operator
begin_operator
place_kettle_0_stoveburner_2 
1
39 0
2
0 38 1 0
0 23 3 0
15
end_operator
begin_operator
place_knife_0_countertop_1 
1
25 0
1
0 38 2 0
15
end_operator
begin_operator
place_knife_0_countertop_2 
1
26 0
1
0 38 2 0
15
end_operator
begin_operator
place_pan_0_cabinet_5 
2
1 0
24 0
2
0 38 3 0
0 15 -1 0
15
end_operator
begin_operator
place_pan_0_countertop_1 
1
25 0
1
0 38 3 0
15
end_operator
begin_operator
place_pan_0_countertop_2 
1
26 0
1
0 38 3 0
15
end_operator
begin_operator
place_pan_0_stoveburner_0 
1
36 0
5
0 38 3 0
2 45 0 55 0 60 -1 0
2 45 0 57 0 61 -1 0
1 45 0 58 -1 0
0 21 3 1
15
end_operator
begin_operator
place_pan_0_stoveburner_1 
1
37 0
5
0 38 3 0
2 47 0 55 0 60 -1 0
2 47 0 57 0 61 -1 0
1 47 0 58 -1 0
0 22 3 1
15
end_operator
begin_operator
place_pan_0_stoveburner_2 
1
39 0
5
0 38 3 0
2 49 0 55 0 60 -1 0
2 49 0 57 0 61 -1 0
1 49 0 58 -1 0
0 23 3 1
15
end_operator
begin_operator
place_pot_0_cabinet_5 
2
1 0
24 0
2
0 38 4 0
0 16 -1 0
15
end_operator
begin_operator
place_pot_0_countertop_1 
1
25 0
1
0 38 4 0
15
end_operator
begin_operator
place_pot_0_countertop_2 
1
26 0
1
0 38 4 0
15
end_operator
begin_operator
place_pot_0_stoveburner_0 
1
36 0
5
0 38 4 0
2 45 0 51 0 60 -1 0
2 45 0 53 0 61 -1 0
1 45 0 59 -1 0
0 21 3 2
15
end_operator
begin_operator
place_pot_0_stoveburner_1 
1
37 0
5
0 38 4 0
2 47 0 51 0 60 -1 0
2 47 0 53 0 61 -1 0
1 47 0 59 -1 0
0 22 3 2
15
end_operator
begin_operator
place_pot_0_stoveburner_2 
1
39 0
5
0 38 4 0
2 49 0 51 0 60 -1 0
2 49 0 53 0 61 -1 0
1 49 0 59 -1 0
0 23 3 2
15
end_operator
begin_operator
place_potato_0_countertop_1 
1
25 0
1
0 38 5 0
15
end_operator
begin_operator
place_potato_0_countertop_2 
1
26 0
1
0 38 5 0
15
end_operator
begin_operator
place_potato_0_microwave_0 
2
2 0
29 0
2
0 38 5 0
0 17 -1 0
15
end_operator
begin_operator
place_potato_0_pan_0 
2
8 1
30 0
2
0 38 5 0
0 54 -1 0
15
end_operator
begin_operator
place_potato_0_pot_0 
2
9 1
31 0
2
0 38 5 0
0 50 -1 0
15
end_operator
begin_operator
place_potato_1_countertop_1 
1
25 0
1
0 38 6 0
15
end_operator
begin_operator
place_potato_1_countertop_2 
1
26 0
1
0 38 6 0
15
end_operator
begin_operator
place_potato_1_microwave_0 
2
2 0
29 0
2
0 38 6 0
0 18 -1 0
15
end_operator
begin_operator
place_potato_1_pan_0 
2
8 1
30 0
2
0 38 6 0
0 56 -1 0
15
end_operator
begin_operator
place_potato_1_pot_0 
2
9 1
31 0
2
0 38 6 0
0 52 -1 0
15
end_operator
begin_operator
place_potatosliced_from_potato_0_1_countertop_1 
1
25 0
1
0 38 7 0
15
end_operator
begin_operator
place_potatosliced_from_potato_0_1_countertop_2 
1
26 0
1
0 38 7 0
15
end_operator
begin_operator
place_potatosliced_from_potato_0_1_microwave_0 
2
2 0
29 0
2
0 38 7 0
0 19 -1 0
15
end_operator
begin_operator
place_potatosliced_from_potato_0_1_pan_0 
2
8 1
30 0
3
0 38 7 0
1 58 0 60 -1 0
0 55 -1 0
15
end_operator
begin_operator
place_potatosliced_from_potato_0_1_pot_0 
2
9 1
31 0
3
0 38 7 0
1 59 0 60 -1 0
0 51 -1 0
15
end_operator
begin_operator
place_potatosliced_from_potato_1_1_countertop_1 
1
25 0
1
0 38 8 0
15
end_operator
begin_operator
place_potatosliced_from_potato_1_1_countertop_2 
1
26 0
1
0 38 8 0
15
end_operator
begin_operator
place_potatosliced_from_potato_1_1_microwave_0 
2
2 0
29 0
2
0 38 8 0
0 20 -1 0
15
end_operator
begin_operator
place_potatosliced_from_potato_1_1_pan_0 
2
8 1
30 0
3
0 38 8 0
1 58 0 61 -1 0
0 57 -1 0
15
end_operator
begin_operator
place_potatosliced_from_potato_1_1_pot_0 
2
9 1
31 0
3
0 38 8 0
1 59 0 61 -1 0
0 53 -1 0
15
end_operator
begin_operator
reach-goal-0 
1
60 0
1
0 62 -1 0
0
end_operator
begin_operator
reach-goal-1 
1
61 0
1
0 62 -1 0
0
end_operator
begin_operator
slice_potato_0_knife_0 
3
38 2
10 1
32 0
5
0 5 -1 0
0 3 1 0
1 17 0 19 -1 0
1 54 0 55 -1 0
1 50 0 51 -1 0
15
end_operator
begin_operator
slice_potato_1_knife_0 
3
38 2
11 1
33 0
5
0 6 -1 0
0 4 1 0
1 18 0 20 -1 0
1 56 0 57 -1 0
1 52 0 53 -1 0
15
end_operator
begin_operator
toggleoff_microwave_0 
1
29 0
1
0 43 0 1
15
end_operator
begin_operator
toggleoff_stoveknob_0 
1
40 0
4
1 21 1 58 -1 1
1 21 2 59 -1 1
0 45 -1 1
0 44 0 1
15
end_operator
begin_operator
toggleoff_stoveknob_1 
1
41 0
4
1 22 1 58 -1 1
1 22 2 59 -1 1
0 47 -1 1
0 46 0 1
15
end_operator
begin_operator
toggleoff_stoveknob_2 
1
42 0
4
1 23 1 58 -1 1
1 23 2 59 -1 1
0 49 -1 1
0 48 0 1
15
end_operator
begin_operator
toggleon_microwave_0 
2
2 1
29 0
3
1 19 0 60 -1 0
1 20 0 61 -1 0
0 43 1 0
15
end_operator
begin_operator
toggleon_stoveknob_0 
1
40 0
4
1 21 1 58 -1 0
1 21 2 59 -1 0
0 45 -1 0
0 44 1 0
15
end_operator
begin_operator
toggleon_stoveknob_1 
1
41 0
4
1 22 1 58 -1 0
1 22 2 59 -1 0
0 47 -1 0
0 46 1 0
15
end_operator
begin_operator
toggleon_stoveknob_2 
1
42 0
4
1 23 1 58 -1 0
1 23 2 59 -1 0
0 49 -1 0
0 48 1 0
15
end_operator
0
