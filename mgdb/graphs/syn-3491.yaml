id: syn-3491
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_C, length: 0.26115563523006563, volume: 0.1986781842425648, height: 0.7746828461114176}
- {id: 1, label: LEG_B, length: 0.2452255326974971, volume: 0.231085860049858, height: 0.26006006006006005}
- {id: 2, label: LOWBODY, length: 0.049028919787093984, volume: 0.04829265464664619,
  height: 0.6621621621621622}
- {id: 3, label: BODY, length: 0.04338513622291395, volume: 0.030958316424140535,
  height: 0.8427927927927928}
- {id: 4, label: LOWBODY, length: 0.05810157045151358, volume: 0.10197692619862023,
  height: 0.5945945945945945}
- {id: 5, label: LOWBODY, length: 0.03493837779462817, volume: 0.031190213925444955,
  height: 0.7111486486486485}
- {id: 6, label: UNLABELED, length: 0.014641405218108774, volume: 0.0024349237636964462,
  height: 0.7957957957957958}
- {id: 7, label: HEAD, length: 0.05823062965771362, volume: 0.12557249695634531, height: 0.9118404118404118}
- {id: 8, label: LEG_A, length: 0.235292792940465, volume: 0.22981042379268365, height: 0.2801238738738739}
edges:
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 8]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [6, 7]
