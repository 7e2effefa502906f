id: syn-1042
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.1958103077751983, volume: 0.2028569013608317, height: 0.4509132420091326}
- {id: 1, label: ARM_B, length: 0.12415228578714455, volume: 0.09627250443749473,
  height: 0.7933293627159023}
- {id: 2, label: LOWBODY, length: 0.03151621444520919, volume: 0.05443326853182318,
  height: 0.6438356164383562}
- {id: 3, label: LEG_A, length: 0.25343540913613644, volume: 0.28129490322035333,
  height: 0.2950913242009133}
- {id: 4, label: LOWARM_A, length: 0.07788931485810961, volume: 0.03744400304285352,
  height: 0.8518835616438356}
- {id: 5, label: LOWBODY, length: 0.0707865022562836, volume: 0.058659453976840505,
  height: 0.696522655426765}
- {id: 6, label: LOWBODY, length: 0.03725075837990125, volume: 0.040486856563266,
  height: 0.732876712328767}
- {id: 7, label: BODY, length: 0.01804239125958856, volume: 0.010227368776941931,
  height: 0.8013698630136986}
- {id: 8, label: UNLABELED, length: 0.012307847324896471, volume: 0.009382131687938467,
  height: 0.8356164383561644}
- {id: 9, label: HEAD, length: 0.05147117769848994, volume: 0.11436057814216889, height: 0.9246575342465753}
- {id: 10, label: ARM_A, length: 0.12733779107904186, volume: 0.09458203025948779,
  height: 0.7974985110184631}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [1, 7]
- [1, 10]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 8]
- [4, 9]
- [4, 10]
- [5, 6]
- [6, 7]
- [7, 8]
- [7, 10]
- [8, 9]
- [8, 10]
