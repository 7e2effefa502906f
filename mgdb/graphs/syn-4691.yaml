id: syn-4691
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c5
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_B, length: 0.1461990515733432, volume: 0.11185201118520109, height: 0.7337083919362399}
- {id: 1, label: HEAD_UPARM, length: 0.07428168900744568, volume: 0.16555531655553163,
  height: 0.9042721518987341}
- {id: 2, label: LEG_A, length: 0.02660494584840345, volume: 0.013479601347960134,
  height: 0.19620253164556964}
- {id: 3, label: LEG_B, length: 0.05131635649205663, volume: 0.04739370473937047,
  height: 0.2852320675105485}
- {id: 4, label: UNLABELED, length: 0.025242123039383054, volume: 0.0046605004660500455,
  height: 0.2158227848101266}
- {id: 5, label: BODY, length: 0.057315260243827625, volume: 0.09321000932100092,
  height: 0.7162447257383966}
- {id: 6, label: LEG_A, length: 0.06214189069574537, volume: 0.05133720513372051,
  height: 0.272767229254571}
- {id: 7, label: BODY_LEGS, length: 0.11722349211074172, volume: 0.303577830357783,
  height: 0.4996483825597749}
- {id: 8, label: ARM_A, length: 0.10111085912566291, volume: 0.08467770846777083,
  height: 0.6974683544303796}
- {id: 9, label: LOWBODY, length: 0.05704014259975143, volume: 0.03549150354915035,
  height: 0.5822784810126582}
- {id: 10, label: LEG_A, length: 0.04176715556766335, volume: 0.016921201692120167,
  height: 0.11251758087201125}
- {id: 11, label: UNLABELED, length: 0.021983749966895703, volume: 0.0020793002079300205,
  height: 0.1843354430379747}
- {id: 12, label: LEG_B, length: 0.03900911648060486, volume: 0.0207213020721302,
  height: 0.014240506329113924}
- {id: 13, label: UNLABELED, length: 0.019048764561060763, volume: 0.0005019000501900049,
  height: 0.5537974683544303}
- {id: 14, label: LEG_B, length: 0.023938839623454788, volume: 0.010683301068330105,
  height: 0.17141350210970466}
- {id: 15, label: LEG_A, length: 0.0377131386072991, volume: 0.01218900121890012,
  height: 0.09945750452079566}
- {id: 16, label: UNLABELED, length: 0.0300058176285548, volume: 0.0006453000645300064,
  height: 0.5822784810126581}
- {id: 17, label: LEG_B, length: 0.06805760682810558, volume: 0.025023302502330248,
  height: 0.07489451476793249}
edges:
- [0, 1]
- [0, 5]
- [0, 8]
- [1, 5]
- [1, 8]
- [2, 3]
- [2, 4]
- [2, 10]
- [2, 11]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 6]
- [4, 11]
- [4, 14]
- [5, 7]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 11]
- [6, 14]
- [7, 9]
- [8, 13]
- [8, 16]
- [10, 11]
- [10, 12]
- [10, 15]
- [10, 17]
- [11, 14]
- [12, 15]
- [12, 17]
- [13, 16]
- [14, 15]
- [14, 17]
- [15, 17]
