# The verbs of service commands and their GPSR synonyms. A command is S[imp]; its
# meaning is one action term (parser/src/lf.rs); docs/parser.md gives the goal each
# action becomes.

# Delivery: a person gets a thing. "bring X to P", "bring P X", and "bring X", which
# is to the speaker.
bring | give | deliver | hand | serve | get | fetch | take | carry | pass | offer | return := (S[imp]/PP[to])/NP : \x r. bring(x, r)
bring | give | hand | serve | get | fetch | pass | offer | deliver := (S[imp]/NP)/NP : \r x. bring(x, r)
bring | deliver | serve | hand | give | pass | carry | bring back | fetch me | get me | find me := S[imp]/NP : \x. bring(x, me)
# Wanting something is asking for it.
i want | i would like | i need | i would love | i will have | i will take | can i have | could i have | can i get | could i get | may i have | i would like to have | i want to have | i am looking for := S[imp]/NP : \x. bring(x, me)
wants | would like | needs | would love | asks for | asked for | is asking for | is waiting for := (S[imp]\NP)/NP : \x p. bring(x, p)

# Grasping: the robot holds a thing.
take | grasp | grab | pick up | get | fetch | collect | retrieve | lift | hold | seize | catch := S[imp]/NP : \x. take(x)
pick | take                                 := (S[imp]/Prt)/NP : \x u. take(x)
up                                          := Prt : up

# Finding: the robot sees a thing and knows where it is.
find | locate | look for | search for | spot | detect | identify | seek | search | find out where is | look around for := S[imp]/NP : \x. find(x)

# Going: the robot goes to a room, a piece of furniture or a person.
go | navigate | move | drive | head | proceed | walk | come | return | go back | get back | come back | run | get | travel | roll := S[imp]/PP[to] : \p. go(p)
enter | visit | approach | reach | go into | move into | head into := S[imp]/NP : \p. go(p)
come here | come over here | come over | come back | come back here := S[imp] : go(me)

# Placing: the robot puts a thing on a piece of furniture.
put | place | set | leave | drop | deposit | lay | put down | place down | set down | drop off | store | position := (S[imp]/PP[loc])/NP : \x l. put(x, l)

# People: follow, guide, meet, greet (the GPSR laws). "Take Bob to the kitchen" is
# read as bring(bob, the(kitchen1)) above, and a person brought somewhere is guided.
follow | accompany | go after | come after | track := S[imp]/NP : \p. follow(p)
follow | go after                           := (S[imp]/PP[to])/NP : \p l. follow(p, l)
guide | escort | lead | conduct | accompany | show the way to := (S[imp]/PP[to])/NP : \p l. guide(p, l)
guide | escort | lead | conduct             := S[imp]/NP : \p. guide(p)
meet | contact | find and meet | wait for | get to know | get acquainted with := S[imp]/NP : \p. meet(p)
greet | salute | welcome | say hello to | say hi to | wave to | wave at := S[imp]/NP : \p. greet(p)
introduce yourself to | present yourself to := S[imp]/NP : \p. introduce(p)
introduce yourself | present yourself       := S[imp] : introduce(me)
# Talking, counting, answering. "Tell the time" with no one named is said to the
# person the command is about, or else to the speaker (say).
count                                       := S[imp]/NP : \x. count(x)
tell | say to | ask | inform                := (S[imp]/S[emb])/NP : \p s. tell(p, s)
tell | say to | ask                         := (S[imp]/NP)/NP : \p x. tell(p, x)
tell | say                                  := S[imp]/NP : \x. say(x)
tell | say                                  := S[imp]/S[emb] : \s. say(s)
say | tell                                  := (S[imp]/PP[to])/NP : \x p. tell(p, x)
say | tell                                  := (S[imp]/PP[to])/S[emb] : \s p. tell(p, s)
answer | respond to | reply to              := S[imp]/NP : \q. answer(q)

# What the robot cannot do, understood so that it can say so, and what it can instead
# ("I cannot open the door. I can bring things, ..."): the verb is data, the one said
# ("tidy up" is said back as "tidy"). "Make me a sandwich" is for someone.
open | open up   := S[imp]/NP : \x. cannot(open, x)
close            := S[imp]/NP : \x. cannot(close, x)
shut             := S[imp]/NP : \x. cannot(shut, x)
clean | clean up := S[imp]/NP : \x. cannot(clean, x)
wipe             := S[imp]/NP : \x. cannot(wipe, x)
dust             := S[imp]/NP : \x. cannot(dust, x)
mop              := S[imp]/NP : \x. cannot(mop, x)
vacuum           := S[imp]/NP : \x. cannot(vacuum, x)
tidy | tidy up   := S[imp]/NP : \x. cannot(tidy, x)
wash             := S[imp]/NP : \x. cannot(wash, x)
cook             := S[imp]/NP : \x. cannot(cook, x)
prepare          := S[imp]/NP : \x. cannot(prepare, x)
make             := S[imp]/NP : \x. cannot(make, x)
repair           := S[imp]/NP : \x. cannot(repair, x)
fix              := S[imp]/NP : \x. cannot(fix, x)
lock             := S[imp]/NP : \x. cannot(lock, x)
unlock           := S[imp]/NP : \x. cannot(unlock, x)
fold             := S[imp]/NP : \x. cannot(fold, x)
cook             := (S[imp]/NP)/NP : \r x. cannot(cook, x)
prepare          := (S[imp]/NP)/NP : \r x. cannot(prepare, x)
make             := (S[imp]/NP)/NP : \r x. cannot(make, x)
