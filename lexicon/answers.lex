# Statements: answers to the robot's questions ("on the dining table", "I don't know",
# "it is not on the cabinet"), who the speaker is, yes and no, and social words.

# Where a thing is. A place on its own (a PP or a place NP) is a fragment answer.
is | 's | are | was | were | should be | must be | might be | could be | may be | will be | is probably | is likely | is still | are still | lies | stands | sits := (S[dcl]\NP)/PP[loc] : \l x. is(x, l)
saw | left | put | placed | dropped | have seen | found | last saw | spotted | noticed | remember seeing | put down := ((S[dcl]\NP)/PP[loc])/NP : \x l s. is(x, l)
can find | will find | should find | could find | may find | might find | can get | will see := ((S[dcl]\NP)/PP[loc])/NP : \x l s. is(x, l)
did not see | have not seen | never saw | could not see := ((S[dcl]\NP)/PP[loc])/NP : \x l s. is(x, not(l))
has | took | is holding | has got | is carrying | carries | holds := (S[dcl]\NP)/NP : \x p. has(p, x)
# Hedges mean nothing more: the robot checks anyway.
i think | i believe | i guess | i suppose | maybe | perhaps | probably | possibly | i am pretty sure | i am sure | i remember | as far as i know | i think that | i believe that | yes | no | well | hmm | um | uh | okay | let me think := S[dcl]/S[dcl] : \s. s  @ 1
maybe | perhaps | probably | possibly | try | check | look | somewhere | try looking | have a look | look somewhere | i think | i believe | i guess := PP[loc]/PP[loc] : \l. l  @ 1
try | check                                := PP[loc]/NP : \x. at(x)  @ 2
# Hedges before a place ("maybe the cabinet"), and after a place or a statement ("on the
# table, I guess"); "yes" before a place confirms it.
maybe | perhaps | probably | possibly | i think | i guess := NP[X]/NP[X] : \x. x  @ 1
i think | i guess | i believe | i suppose | maybe | probably | perhaps | i think so | right := PP[loc]\PP[loc] : \l. l  @ 1
i think | i guess | i believe | i suppose | maybe | probably | perhaps := S[dcl]\S[dcl] : \s. s  @ 1
i think | i guess | i believe | i suppose | maybe | probably | perhaps := NP[X]\NP[X] : \x. x  @ 1
yes | yeah | yes it is | well | hmm | um | uh | okay | oh | sure := PP[loc]/PP[loc] : \l. l  @ 1
,                                           := PP[loc]/PP[loc] : \l. l  @ 1
,                                           := PP[loc]\PP[loc] : \l. l  @ 1

# Not knowing where a thing is: the robot must search.
i do not know | do not know | i have no idea | no idea | i have no clue | no clue | not sure | i am not sure | i do not remember | i can not remember | no one knows | nobody knows | who knows | i forgot | i have forgotten | i have not seen it | i did not see it | beats me | i could not tell you | i can not tell you | i do not have a clue | i really do not know | sorry i do not know | i am afraid i do not know | no i do not know | i have no idea where it is | i do not know where it is | not a clue | i have not got a clue | i have not a clue := S[dcl] : dontknow
where it is | where they are | where that is | about that := S[dcl]\S[dcl] : \s. s  @ 1

# Who the speaker is. Said before a command, it says who "me" is in it: "I am Alice,
# bring me a coke".
i am | my name is | this is | it is | here is  := (S[imp]/S[imp])/NP : \p s. as(p, s)

# Who the speaker is.
i am | my name is | this is | it is | call me | you can call me | they call me | i am called | people call me | name is | the name is | here is | it is me | this is me := S[dcl]/NP : \p. be(i, p)

# Yes and no.
yes | yeah | yep | yup | sure | of course | correct | right | that is right | that is correct | exactly | okay | affirmative | indeed | absolutely | certainly | definitely | yes please | please do | go ahead | sounds good | fine | alright | all right | true | yes it is | yes that is right | you got it | that is it | good | sure thing | yes i am | yes it is | yes i do | yes you can | that would be great | exactly right := S[intj] : yes
no | nope | nah | no way | not really | that is wrong | that is not right | that is not correct | wrong | incorrect | negative | no thanks | no thank you | not at all | false | not that | no it is not | that is not it | absolutely not | certainly not | definitely not | of course not | i do not think so | i think not | no i am not | no i do not | not really no := S[intj] : no

# Social words: the robot can answer in kind, but there is nothing to do.
hello | hi | hey | good morning | good afternoon | good evening | greetings | hello there | hi there | hey there | howdy | how are you | how are you doing | nice to meet you | pleased to meet you := S[intj] : hello
hello | hi | hey | good morning | good afternoon | good evening | hello there | hi there | sorry | excuse me | well | oh := S[X]/S[X] : \s. s  @ 1
thanks | thank you | thank you very much | thanks a lot | cheers | many thanks | great thanks | thank you robot := S[intj] : thanks
# Stopping: the robot stops the order it serves for the speaker ("stop" while it follows
# someone ends the following).
stop | stop it | stop that | stop now | stop please | please stop | cancel | cancel it | cancel that | cancel the order | cancel my order | cancel this order | never mind | nevermind | forget it | forget about it | forget that | not that one | abort | halt | that is enough | stop following me | you can stop := S[intj] : stop
goodbye | good bye | bye | see you | good night | bye bye | see you later | farewell := S[intj] : bye
