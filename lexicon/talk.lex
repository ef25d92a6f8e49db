# What a person may ask the robot to tell, say or answer (GPSR's "talk" commands):
# topics, not things in the home.

question | quiz | riddle | query            := N[sg] : question
questions                                   := N[pl] : question
joke | funny story                          := N[sg] : joke
jokes                                       := N[pl] : joke
time | hour                                 := N[sg] : time
date | day | day of the week | day of the month | day of the year := N[sg] : date
weather | weather forecast                  := N[sg] : weather
news                                        := N[sg] : news
name                                        := N[sg] : name
your name | your team 's name | the name of your team | your team name | the name of your team := NP[sg] : yourname
something about yourself | about yourself   := NP[sg] : yourself
hello | hi | goodbye                        := NP[sg] : hello  @ 1
the name of                                 := NP[sg]/NP : \x. nameof(x)
what time it is | what time is it | what day it is | what day is today | what day is it | what day today is | what is the date | what the date is := S[emb] : time
how many                                    := QNP/N[pl] : \n. howmany(n)
there are | there is                        := (S[emb]\QNP)/PP[loc] : \l n. count(n, l)
there are | there is                        := S[emb]\QNP : \n. count(n)
