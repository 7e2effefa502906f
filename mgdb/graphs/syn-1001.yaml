id: syn-1001
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16668959038234815, volume: 0.09918957011980269,
  height: 0.8688683827100536}
- {id: 1, label: LEG_B, length: 0.21998142501232928, volume: 0.22295630725863286,
  height: 0.2746478873239437}
- {id: 2, label: BODY, length: 0.06706194868274691, volume: 0.03215292459478506, height: 0.7645875251509056}
- {id: 3, label: LOWBODY, length: 0.0709323791076795, volume: 0.17979210711768853,
  height: 0.6488262910798123}
- {id: 4, label: HEAD, length: 0.08447112664561482, volume: 0.13451374207188163, height: 0.8864954432477214}
- {id: 5, label: LEG_A, length: 0.22417393978693312, volume: 0.2337914023960536, height: 0.26190476190476186}
- {id: 6, label: ARM_A, length: 0.16668959038234815, volume: 0.09760394644115576,
  height: 0.8688683827100536}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
