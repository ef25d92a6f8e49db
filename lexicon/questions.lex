# Questions to the robot: S[wh] (where, what, how many) and S[q] (yes or no).

do you know where | tell me where | can you tell me where | could you tell me where | i wonder where := (S[wh]/Cop)/NP : \x c. whereis(x)
is | are | was | were                       := Cop : is
where is | where are | where can i find | where do i find | where could i find | where should i look for | do you know where is | tell me where is := S[wh]/NP : \x. whereis(x)
what are you doing | what is going on | what are you up to | what are you working on | what is your task | what is your current task | what are you busy with := S[wh] : doing
what do you know | what have you learned | what do you know so far | what have you learnt | what do you believe | what did you learn | what have you found out := S[wh] : knowledge
what do you know about | what have you learned about | what did you learn about := S[wh]/NP : \x. knowledge(x)
what can you do | what are you able to do | how can you help | what do you do | what can you do for me | how can you help me | what are your abilities | what are your skills := S[wh] : abilities
who are you | what is your name | what are you | what should i call you | introduce yourself please := S[wh] : identity
do you have | have you got | are you holding | are you carrying | did you get | did you grab | have you grabbed := S[q]/NP : \x. have(x)
did you find | have you found | have you seen | did you see | do you see | can you see | have you located := S[q]/NP : \x. seen(x)
is | are | was                              := (S[q]/PP[loc])/NP : \x l. isat(x, l)
are there | is there | are | is             := (S[wh]\QNP)/PP[loc] : \l n. count(n, l)
are there | is there | do you see | can you see | are | do you know := S[wh]\QNP : \n. count(n)
