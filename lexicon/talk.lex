# What a person may ask the robot to tell, say or answer (GPSR's "talk" commands):
# topics, not things in the home; and how it is asked to count and compare things.
# The symbols in topic(...) and most(...) are the GPSR laws' own (docs/parser.md): the
# interpreter takes them as they are written here.

# Questions and quizzes: the person asks, the robot answers ("answer a question").
question | quiz | riddle | query            := N[sg] : question
questions | quizzes | riddles               := N[pl] : question
the question of | the quiz of | a question of | a quiz of | the questions of | the riddle of := NP[sg]/NP : \p. questionof(p)
her question | her quiz | his question | his quiz := NP[sg] : questionof(her)
their question | their quiz | their questions := NP[sg] : questionof(them)

# What the robot can tell: told(Person, Topic).
the time | the current time | what time it is | what time is it | the hour | what the time is := NP[sg] : topic(time)
what day is today | what day it is today | what day today is | what day it is | what day is it | which day is today | today 's date | the date | the date today | the date of today | what the date is | what is the date | the day today | today 's day := NP[sg] : topic(today)
what day is tomorrow | what day it is tomorrow | what day tomorrow is | which day is tomorrow | tomorrow 's date | the date tomorrow | the date of tomorrow | the day tomorrow | tomorrow 's day | what day it will be tomorrow := NP[sg] : topic(tomorrow)
the day of the week | what day of the week it is | what day of the week is it | the weekday | which day of the week it is := NP[sg] : topic(weekday)
the day of the month | what day of the month it is | what day of the month is it | the date of the month := NP[sg] : topic(monthday)
your teams name | your team 's name | your team name | the name of your team | the team 's name | the team name | the name of the team | your teams names := NP[sg] : topic(teamname)
your teams country | your team 's country | your team country | the country of your team | the team 's country | the country of the team | where your team is from | where your team comes from := NP[sg] : topic(teamcountry)
your teams affiliation | your team 's affiliation | your team affiliation | the affiliation of your team | the team 's affiliation | the affiliation of the team | your affiliation := NP[sg] : topic(teamaffiliation)
something about yourself | something about you | a fact about yourself | about yourself | who you are := NP[sg] : topic(aboutme)
# Topics it cannot tell yet: it says so.
joke | funny story                          := N[sg] : joke
jokes                                       := N[pl] : joke
weather | weather forecast                  := N[sg] : weather
news                                        := N[sg] : news
your name                                   := NP[sg] : yourname
hello | hi | goodbye                        := NP[sg] : hello  @ 1

# Comparing things: "the heaviest drink on the dinner table"; toldextreme(P, S, C, L).
biggest                                     := N[X]/N[X] : \n. most(biggest, n)
largest                                     := N[X]/N[X] : \n. most(largest, n)
smallest | tiniest                          := N[X]/N[X] : \n. most(smallest, n)
heaviest                                    := N[X]/N[X] : \n. most(heaviest, n)
lightest                                    := N[X]/N[X] : \n. most(lightest, n)
thinnest | slimmest                         := N[X]/N[X] : \n. most(thinnest, n)
what is | which is | which one is | what are := S[emb]/NP : \x. which(x)
# Asked outright, "what is the heaviest drink on the shelf" is "tell me".
what is | which is | which one is            := S[imp]/NP : \x. tell(me, which(x))  @ 1

# Counting: "how many drinks there are on the shelf", "how many sitting persons are in
# the hallway", "how many people in the office are wearing white t shirts".
how many                                    := QNP/N[pl] : \n. howmany(n)
there are | there is | are | is             := (S[emb]\QNP)/PP[loc] : \l n. count(n, l)
there are | there is                        := S[emb]\QNP : \n. count(n)
are | is                                    := (S[emb]\QNP)/(N[X]\N[X]) : \m n. count(n, m(person))
in | inside                                 := (QNP\QNP)/NP : \l q. loc(q, in(l))
at | by | next to | near                    := (QNP\QNP)/NP : \l q. loc(q, at(l))
on                                          := (QNP\QNP)/NP : \l q. loc(q, on(l))
