id: syn-2726
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_C, length: 0.30562335053944073, volume: 0.20135654990888843,
  height: 0.8085985944605211}
- {id: 1, label: LEG_B, length: 0.2496221713604938, volume: 0.24336910305729906, height: 0.2706703482129161}
- {id: 2, label: LOWBODY, length: 0.08636452276068135, volume: 0.04717554160761288,
  height: 0.7001434720229555}
- {id: 3, label: LOWBODY, length: 0.04063803266403137, volume: 0.08787203887426605,
  height: 0.6454381210478771}
- {id: 4, label: BODY, length: 0.038842510220567415, volume: 0.06742255517311196,
  height: 0.7452574525745257}
- {id: 5, label: HEAD, length: 0.06125211613549077, volume: 0.11783761895120469, height: 0.9077743902439025}
- {id: 6, label: LEG_A, length: 0.21765729631929487, volume: 0.23496659242761694,
  height: 0.4588306521363084}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
