begin_version
3
end_version
begin_metric
1
end_metric
16
begin_variable
var0
-1
2
Atom f_robotat_start()
NegatedAtom f_robotat_start()
end_variable
begin_variable
var1
-1
2
Atom f_robotat_cabinet_0()
NegatedAtom f_robotat_cabinet_0()
end_variable
begin_variable
var2
-1
2
Atom f_robotat_countertop_0()
NegatedAtom f_robotat_countertop_0()
end_variable
begin_variable
var3
-1
2
Atom f_robotat_faucet_0()
NegatedAtom f_robotat_faucet_0()
end_variable
begin_variable
var4
-1
2
Atom f_robotat_mug_0()
NegatedAtom f_robotat_mug_0()
end_variable
begin_variable
var5
-1
2
Atom f_robotat_sinkbasin_0()
NegatedAtom f_robotat_sinkbasin_0()
end_variable
begin_variable
var8
-1
2
Atom f_isopen_cabinet_0()
NegatedAtom f_isopen_cabinet_0()
end_variable
begin_variable
var6
-1
2
Atom f_istoggled_faucet_0()
NegatedAtom f_istoggled_faucet_0()
end_variable
begin_variable
var7
-1
2
Atom f_waterrunning_sinkbasin_0()
NegatedAtom f_waterrunning_sinkbasin_0()
end_variable
begin_variable
var9
-1
2
Atom f_isblocked_mug_0()
NegatedAtom f_isblocked_mug_0()
end_variable
begin_variable
var10
-1
2
Atom f_ispickedup_mug_0()
NegatedAtom f_ispickedup_mug_0()
end_variable
begin_variable
var11
-1
2
Atom f_handempty()
NegatedAtom f_handempty()
end_variable
begin_variable
var12
-1
2
Atom f_parentreceptacles_mug_0_cabinet_0()
NegatedAtom f_parentreceptacles_mug_0_cabinet_0()
end_variable
begin_variable
var13
-1
2
Atom f_parentreceptacles_mug_0_sinkbasin_0()
NegatedAtom f_parentreceptacles_mug_0_sinkbasin_0()
end_variable
begin_variable
var14
-1
2
Atom f_slotfree_sinkbasin_0()
NegatedAtom f_slotfree_sinkbasin_0()
end_variable
begin_variable
var15
-1
2
Atom f_isdirty_mug_0()
NegatedAtom f_isdirty_mug_0()
end_variable
35
begin_mutex_group
fw
2
0 0
1 0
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
8 0
end_mutex_group
begin_mutex_group
fw
2
0 0
9 1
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
11 1
end_mutex_group
begin_mutex_group
fw
2
0 0
12 1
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
14 1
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
1 0
2 0
end_mutex_group
begin_mutex_group
fw
2
1 0
3 0
end_mutex_group
begin_mutex_group
fw
2
1 0
4 0
end_mutex_group
begin_mutex_group
fw
2
1 0
5 0
end_mutex_group
begin_mutex_group
fw
2
2 0
3 0
end_mutex_group
begin_mutex_group
fw
2
2 0
4 0
end_mutex_group
begin_mutex_group
fw
2
2 0
5 0
end_mutex_group
begin_mutex_group
fw
2
3 0
4 0
end_mutex_group
begin_mutex_group
fw
2
3 0
5 0
end_mutex_group
begin_mutex_group
fw
2
4 0
5 0
end_mutex_group
begin_mutex_group
fw
2
7 0
8 1
end_mutex_group
begin_mutex_group
fw
2
7 1
8 0
end_mutex_group
begin_mutex_group
fw
2
10 0
11 0
end_mutex_group
begin_mutex_group
fw
2
10 0
12 0
end_mutex_group
begin_mutex_group
fw
2
10 0
13 0
end_mutex_group
begin_mutex_group
fw
2
10 1
11 1
end_mutex_group
begin_mutex_group
fw
2
11 1
12 0
end_mutex_group
begin_mutex_group
fw
2
11 1
13 0
end_mutex_group
begin_mutex_group
fw
2
12 0
13 0
end_mutex_group
begin_mutex_group
fw
2
13 0
14 0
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
1
0
1
0
0
1
0
0
end_state
begin_goal
1
15 1
end_goal
33
begin_operator
close_cabinet_0 
1
1 0
2
1 12 0 9 -1 0
0 6 0 1
15
end_operator
begin_operator
goto_cabinet_0_countertop_0 
0
2
0 1 0 1
0 2 -1 0
11
end_operator
begin_operator
goto_cabinet_0_faucet_0 
0
2
0 1 0 1
0 3 -1 0
17
end_operator
begin_operator
goto_cabinet_0_mug_0 
0
2
0 1 0 1
0 4 -1 0
1
end_operator
begin_operator
goto_cabinet_0_sinkbasin_0 
0
2
0 1 0 1
0 5 -1 0
16
end_operator
begin_operator
goto_countertop_0_cabinet_0 
0
2
0 1 -1 0
0 2 0 1
11
end_operator
begin_operator
goto_countertop_0_faucet_0 
0
2
0 2 0 1
0 3 -1 0
7
end_operator
begin_operator
goto_countertop_0_mug_0 
0
2
0 2 0 1
0 4 -1 0
11
end_operator
begin_operator
goto_countertop_0_sinkbasin_0 
0
2
0 2 0 1
0 5 -1 0
6
end_operator
begin_operator
goto_faucet_0_cabinet_0 
0
2
0 1 -1 0
0 3 0 1
17
end_operator
begin_operator
goto_faucet_0_countertop_0 
0
2
0 2 -1 0
0 3 0 1
7
end_operator
begin_operator
goto_faucet_0_mug_0 
0
2
0 3 0 1
0 4 -1 0
17
end_operator
begin_operator
goto_faucet_0_sinkbasin_0 
0
2
0 3 0 1
0 5 -1 0
3
end_operator
begin_operator
goto_mug_0_cabinet_0 
0
2
0 1 -1 0
0 4 0 1
1
end_operator
begin_operator
goto_mug_0_countertop_0 
0
2
0 2 -1 0
0 4 0 1
11
end_operator
begin_operator
goto_mug_0_faucet_0 
0
2
0 3 -1 0
0 4 0 1
17
end_operator
begin_operator
goto_mug_0_sinkbasin_0 
0
2
0 4 0 1
0 5 -1 0
16
end_operator
begin_operator
goto_sinkbasin_0_cabinet_0 
0
2
0 1 -1 0
0 5 0 1
16
end_operator
begin_operator
goto_sinkbasin_0_countertop_0 
0
2
0 2 -1 0
0 5 0 1
6
end_operator
begin_operator
goto_sinkbasin_0_faucet_0 
0
2
0 3 -1 0
0 5 0 1
3
end_operator
begin_operator
goto_sinkbasin_0_mug_0 
0
2
0 4 -1 0
0 5 0 1
16
end_operator
begin_operator
goto_start_cabinet_0 
0
2
0 1 -1 0
0 0 0 1
23
end_operator
begin_operator
goto_start_countertop_0 
0
2
0 2 -1 0
0 0 0 1
15
end_operator
begin_operator
goto_start_faucet_0 
0
2
0 3 -1 0
0 0 0 1
16
end_operator
begin_operator
goto_start_mug_0 
0
2
0 4 -1 0
0 0 0 1
23
end_operator
begin_operator
goto_start_sinkbasin_0 
0
2
0 5 -1 0
0 0 0 1
14
end_operator
begin_operator
open_cabinet_0 
1
1 0
2
1 12 0 9 -1 1
0 6 1 0
15
end_operator
begin_operator
pickup_mug_0 
2
9 1
4 0
5
0 11 0 1
0 10 1 0
0 12 -1 1
0 13 -1 1
1 13 0 14 -1 0
15
end_operator
begin_operator
place_mug_0_cabinet_0 
2
6 0
1 0
3
0 11 -1 0
0 10 0 1
0 12 -1 0
15
end_operator
begin_operator
place_mug_0_countertop_0 
1
2 0
2
0 11 -1 0
0 10 0 1
15
end_operator
begin_operator
place_mug_0_sinkbasin_0 
1
5 0
5
0 11 -1 0
1 8 0 15 -1 1
0 10 0 1
0 13 -1 0
0 14 0 1
15
end_operator
begin_operator
toggleoff_faucet_0 
1
3 0
2
0 7 0 1
0 8 -1 1
15
end_operator
begin_operator
toggleon_faucet_0 
1
3 0
3
1 13 0 15 -1 1
0 7 1 0
0 8 -1 0
15
end_operator
0
