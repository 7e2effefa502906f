id: syn-1041
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.12774472256879676, volume: 0.10176803992894003,
  height: 0.7974985110184631}
- {id: 1, label: LOWARM_A, length: 0.07813822458602787, volume: 0.03756027408848659,
  height: 0.8518835616438356}
- {id: 2, label: LOWBODY, length: 0.07101271363134826, volume: 0.06073936215210219,
  height: 0.696522655426765}
- {id: 3, label: LOWBODY, length: 0.03161693034413398, volume: 0.053379578715844686,
  height: 0.6438356164383561}
- {id: 4, label: BODY, length: 0.03736980007579986, volume: 0.04102867777683783, height: 0.732876712328767}
- {id: 5, label: UNLABELED, length: 0.018100049061658074, volume: 0.008967092462566618,
  height: 0.8013698630136986}
- {id: 6, label: UNLABELED, length: 0.012347179329992169, volume: 0.008459521191100584,
  height: 0.8356164383561644}
- {id: 7, label: HEAD, length: 0.05163566337742938, volume: 0.1144573217155909, height: 0.9246575342465753}
- {id: 8, label: ARM_A, length: 0.12454903740489856, volume: 0.09060147195668725,
  height: 0.7933293627159023}
- {id: 9, label: BODY_LEGS, length: 0.25424530891311936, volume: 0.2865239827425768,
  height: 0.2950913242009133}
- {id: 10, label: LEG_A, length: 0.19324037070679573, volume: 0.19651467726926658,
  height: 0.4509132420091326}
edges:
- [0, 1]
- [0, 5]
- [0, 6]
- [0, 8]
- [1, 6]
- [1, 7]
- [1, 8]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 9]
- [3, 10]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [9, 10]
