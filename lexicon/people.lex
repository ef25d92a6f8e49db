# People: how they look (gestures, postures, clothes of a colour) and what the robot can
# find out about them (name, pose, gesture). The symbols in gesture(...), posture(...),
# dress(colour, garment(...)) and info(...) are the GPSR laws' own (docs/parser.md): the
# interpreter takes them as they are written here, so a word is added in this file
# alone.

# Gestures, after the noun: "the person raising their left arm", "persons waving".
waving | waving their arm | waving their arms | waving their hand | waving at the robot | waving at you | waving at me | waving hello | who waves | that waves := N[X]\N[X] : \n. desc(n, gesture(waving))
raising their left arm | raising the left arm | raising her left arm | raising his left arm | raising left arm | raising their left hand | raising the left hand | with the left arm raised | with their left arm raised | with their left arm up := N[X]\N[X] : \n. desc(n, gesture(raisingleft))
raising their right arm | raising the right arm | raising her right arm | raising his right arm | raising right arm | raising their right hand | raising the right hand | with the right arm raised | with their right arm raised | with their right arm up := N[X]\N[X] : \n. desc(n, gesture(raisingright))
pointing to the left | pointing left | pointing to their left | pointing to her left | pointing to his left | pointing leftwards | who points to the left | that points to the left := N[X]\N[X] : \n. desc(n, gesture(pointingleft))
pointing to the right | pointing right | pointing to their right | pointing to her right | pointing to his right | pointing rightwards | who points to the right | that points to the right := N[X]\N[X] : \n. desc(n, gesture(pointingright))
# Before the noun: "a waving person".
waving                                      := N[X]/N[X] : \n. desc(n, gesture(waving))

# Postures, after the noun and before it: "the person who is sitting", "the sitting person".
sitting | sitting down | seated | who sits | that sits := N[X]\N[X] : \n. desc(n, posture(sitting))
standing | standing up | who stands | that stands := N[X]\N[X] : \n. desc(n, posture(standing))
lying | lying down | laying | laying down | who lies | that lies := N[X]\N[X] : \n. desc(n, posture(lying))
sitting | seated                            := N[X]/N[X] : \n. desc(n, posture(sitting))
standing                                    := N[X]/N[X] : \n. desc(n, posture(standing))
lying | laying                              := N[X]/N[X] : \n. desc(n, posture(lying))

# "The person who is sitting", "persons that are waving": the look said of the noun.
who is | that is | who are | that are | which is | which are := (N[X]\N[X])/(N[X]\N[X]) : \m. m

# Clothes: a colour and a garment, dress(red, garment(shirt)): "wearing a red shirt", "in white t shirts". The
# generator writes "a orange blouse": the article is not checked against the word.
wearing | who is wearing | that is wearing | who are wearing | that are wearing | who wears | that wears | dressed in | in | with := (N[X]\N[X])/Cloth : \c n. desc(n, c)
a | an | the                                := Cloth/Cloth : \c. c
blue | light blue | dark blue | navy        := Cloth/Garment : \g. dress(blue, g)
yellow                                      := Cloth/Garment : \g. dress(yellow, g)
black                                       := Cloth/Garment : \g. dress(black, g)
white                                       := Cloth/Garment : \g. dress(white, g)
red | dark red                              := Cloth/Garment : \g. dress(red, g)
orange                                      := Cloth/Garment : \g. dress(orange, g)
gray | grey | light gray | light grey | dark gray | dark grey := Cloth/Garment : \g. dress(gray, g)
green                                       := Cloth/Garment : \g. dress(green, g)
brown                                       := Cloth/Garment : \g. dress(brown, g)
pink                                        := Cloth/Garment : \g. dress(pink, g)
purple                                      := Cloth/Garment : \g. dress(purple, g)
t shirt | t shirts | tshirt | tshirts | tee shirt | tee shirts | tee | tees := Garment : garment(tshirt)
shirt | shirts                              := Garment : garment(shirt)
blouse | blouses                            := Garment : garment(blouse)
sweater | sweaters | jumper | jumpers | pullover | pullovers | sweatshirt | sweatshirts := Garment : garment(sweater)
coat | coats                                := Garment : garment(coat)
jacket | jackets                            := Garment : garment(jacket)
hoodie | hoodies                            := Garment : garment(hoodie)

# What the robot can tell of a person: "the name of the person in the kitchen".
the name of | the names of | name of := NP[sg]/NP : \x. info(name, x)
the pose of | the posture of | pose of | posture of := NP[sg]/NP : \x. info(pose, x)
the gesture of | gesture of                 := NP[sg]/NP : \x. info(gesture, x)
