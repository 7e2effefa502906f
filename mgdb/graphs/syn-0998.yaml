id: syn-0998
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16954746471129123, volume: 0.10572609728208286,
  height: 0.7995024875621889}
- {id: 1, label: BODY, length: 0.08412775280422856, volume: 0.19350866391063423, height: 0.650186567164179}
- {id: 2, label: HEAD, length: 0.07497293677092166, volume: 0.12023924707538043, height: 0.8945273631840797}
- {id: 3, label: LEG_B, length: 0.26138463776016413, volume: 0.25402410062450526,
  height: 0.2672005824535857}
- {id: 4, label: ARM_A, length: 0.16620020722754866, volume: 0.10572609728208286,
  height: 0.7999999999999998}
- {id: 5, label: LEG_A, length: 0.24376700072584567, volume: 0.22077579382531448,
  height: 0.28139788860575166}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
