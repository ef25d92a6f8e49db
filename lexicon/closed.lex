# Closed-class words: determiners, pronouns, the domain's sort nouns, prepositions,
# conjunctions and politeness. The format is in grammar/src/lexicon.rs and in
# docs/parser.md; the constants of the meanings are listed in parser/src/lf.rs.

# Determiners. An indefinite and a definite description; a definite plural is `all`.
a | an | any | some | one | another         := NP[sg]/N[sg] : \n. a(n)
the | this | that                           := NP[sg]/N[sg] : \n. the(n)
the | these | those | all the | all         := NP[pl]/N[pl] : \n. all(n)
# A number of things, each a thing of its own: "two cokes".
two | a couple of | a pair of               := NP[pl]/N[pl] : \n. number(two, n)
three                                       := NP[pl]/N[pl] : \n. number(three, n)
four                                        := NP[pl]/N[pl] : \n. number(four, n)
five                                        := NP[pl]/N[pl] : \n. number(five, n)
# Containers are the thing they hold: "a can of coke".
can of | bottle of | glass of | cup of | box of | carton of | pack of | packet of := N[sg]/N[sg] : \n. n

# Pronouns.
me | myself                                 := NP[sg] : me
i                                           := NP[sg] : i
you | yourself                              := NP : you
it | this one | that one | the same one     := NP[sg] : it
them | they                                 := NP[pl] : them
him                                         := NP[sg] : him
her                                         := NP[sg] : her
someone | somebody | anyone | anybody       := NP[sg] : a(person)

# The domain's sorts, as nouns.
person | guest | visitor                    := N[sg] : person
people | persons | guests | visitors        := N[pl] : person
room                                        := N[sg] : room
rooms                                       := N[pl] : room
piece of furniture | furniture              := N[sg] : furniture
# Any thing at all: "the heaviest object on the table".
object | thing | item                       := N[sg] : object
objects | things | items                    := N[pl] : object
pieces of furniture                         := N[pl] : furniture

# Prepositions of place: a PP names where.
to | for | towards                          := PP[to]/NP  : \x. x
on | on top of | onto | upon                := PP[loc]/NP : \x. on(x)
in | inside | inside of | into | within     := PP[loc]/NP : \x. in(x)
at | by | next to | near | beside | close to := PP[loc]/NP : \x. at(x)
from | off                                  := PP[loc]/NP : \x. from(x)
with                                        := PP[loc]/NP : \x. with(x)
not                                         := PP[loc]/PP[loc] : \l. not(l)

# Restrictions after a noun phrase: "a coke from the side table".
on | on top of | upon                       := (NP[X]\NP[X])/NP : \l x. loc(x, on(l))
in | inside | inside of                     := (NP[X]\NP[X])/NP : \l x. loc(x, in(l))
at | by | next to | near | beside | close to := (NP[X]\NP[X])/NP : \l x. loc(x, at(l))
from | off                                  := (NP[X]\NP[X])/NP : \l x. loc(x, from(l))
which is | that is | which are | that are | who is | who are | located | placed | lying | standing | sitting := (NP[X]\NP[X])/PP[loc] : \p x. loc(x, p)
# Exclusions: "a drink other than coke".
other than | except | but not | apart from | that is not | which is not := (N[X]\N[X])/NP : \k n. except(n, k)

# Conjunctions: both order the parts of a command. A comma joins too.
and | but | as well as | , | , and | , but   := conj : and
then | and then | , then | , and then | after that | and after that | , after that | afterwards | and afterwards | next | and next | finally | and finally | , and finally | and also := conj : then

# Politeness and address, before or after a sentence; they mean nothing more.
please | kindly | robot | hey robot | hi robot | okay robot | hello robot | now | just | first | first of all := S[X]/S[X] : \s. s
please | thanks | thank you | now | right now | quickly | immediately | for me | as well | too := S[X]\S[X] : \s. s  @ 2
, | , please | please                        := S[X]\S[X] : \s. s  @ 1
,                                           := S[X]/S[X] : \s. s  @ 1
could you | can you | would you | will you | could you please | would you please | can you please | will you please | i want you to | i would like you to | i need you to | you should | you need to | you have to | you must | go and | try to | please go and := S[imp]/S[imp] : \s. s
# Fillers of speech: they mean nothing, and are dropped wherever they stand, unless a
# phrase of more words holds them ("could you please", "hey robot", ", please").
uh | uhh | um | umm | uhm | er | erm | ehm | hmm | ah | eh | mm | please | robot := Filler : filler

# After a noun phrase on its own: "a coke, please".
please | , please | thanks | , thanks       := NP[X]\NP[X] : \x. x  @ 1
