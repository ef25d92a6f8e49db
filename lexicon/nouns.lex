# Nouns and names from the home file. Every entry here is a template: `<kind>` stands
# for each name of each kind in the home (`reasoner/domains/home.json`, or the file
# given with --home), with `$` replaced by the kind's symbol. No home noun is written
# in any lexicon file: the home is the one source of them.
#
# Classes: <kind> <kind.plural> <category> <category.plural> <room> <furniture> <person>

<kind>            := N[sg]  : $
<kind.plural>     := N[pl]  : $
<category>        := N[sg]  : $
<category.plural> := N[pl]  : $
# A bare kind or category is an indefinite: "bring me Pepsi" is "bring me a pepsi".
<kind>            := NP[sg] : a($)  @ 1
<category>        := NP[sg] : a($)  @ 1
<room>            := N[sg]  : $
<furniture>       := N[sg]  : $
# A bare place names it: "go to kitchen", and the answer "dining table".
<room>            := NP[sg] : $     @ 1
<furniture>       := NP[sg] : $     @ 1
<person>          := NP[sg] : $
