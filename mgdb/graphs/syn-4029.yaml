id: syn-4029
topology: ARM*2+BODY+BODY_UPARM+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1140
nodes:
- {id: 0, label: ARM_B, length: 0.15910210280382542, volume: 0.04624198608648206,
  height: 0.8914285714285713}
- {id: 1, label: HEAD, length: 0.035087096151879674, volume: 0.07570590642477151,
  height: 0.878968253968254}
- {id: 2, label: BODY_UPARM, length: 0.06818147403940494, volume: 0.1182649024689674,
  height: 0.8138888888888889}
- {id: 3, label: BODY, length: 0.09441238449399575, volume: 0.21852407584231345, height: 0.6552287581699346}
- {id: 4, label: LEG_B, length: 0.26030166271291444, volume: 0.22725412631291775,
  height: 0.2797619047619047}
- {id: 5, label: LEG_A, length: 0.1974352745683646, volume: 0.22766334742872732, height: 0.5129251700680272}
- {id: 6, label: ARM_A, length: 0.15646871176913882, volume: 0.08498158504978856,
  height: 0.666971916971917}
- {id: 7, label: UNLABELED, length: 0.029011293460476255, volume: 0.0013640703860319193,
  height: 0.5238095238095237}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [6, 7]
