id: syn-4168
topology: ARM*2+BODY+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 870
nodes:
- {id: 0, label: LEG_A, length: 0.0576004605366462, volume: 0.029679831736387, height: 0.1829201101928375}
- {id: 1, label: ARM_A, length: 0.15981461009716058, volume: 0.08892264547791538,
  height: 0.7564534231200898}
- {id: 2, label: LEG_B, length: 0.11170430648994112, volume: 0.1910493105865856, height: 0.45515151515151525}
- {id: 3, label: LOWBODY, length: 0.07711193215258004, volume: 0.20986211731713011,
  height: 0.7324675324675326}
- {id: 4, label: BODY, length: 0.016552430400136094, volume: 0.011451273662070575,
  height: 0.8565656565656566}
- {id: 5, label: LEG_B, length: 0.0478895851557728, volume: 0.022084599205421825,
  height: 0.2835016835016836}
- {id: 6, label: HEAD, length: 0.0706222867137796, volume: 0.10598270623977563, height: 0.9585081585081587}
- {id: 7, label: LEG_A, length: 0.11777452017072043, volume: 0.19233465763028743,
  height: 0.4623376623376624}
- {id: 8, label: LEG_B, length: 0.05029968432162768, volume: 0.023136246786632387,
  height: 0.164983164983165}
- {id: 9, label: LEG_A, length: 0.045942427505969476, volume: 0.01857910726805328,
  height: 0.03232323232323234}
- {id: 10, label: ARM_B, length: 0.17720204025411823, volume: 0.10072446833372281,
  height: 0.72}
- {id: 11, label: UNLABELED, length: 0.025772085623906836, volume: 0.003271792474877307,
  height: 0.2945454545454546}
- {id: 12, label: UNLABELED, length: 0.01594154495373414, volume: 0.00245384435615798,
  height: 0.27070707070707073}
- {id: 13, label: UNLABELED, length: 0.025772085623906836, volume: 0.00046739892498247245,
  height: 0.45818181818181825}
edges:
- [0, 2]
- [0, 5]
- [0, 8]
- [0, 9]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 7]
- [3, 10]
- [4, 6]
- [4, 10]
- [5, 8]
- [5, 12]
- [7, 11]
- [7, 12]
- [8, 9]
- [8, 12]
- [10, 13]
- [11, 12]
