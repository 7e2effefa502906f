id: syn-0202
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: walk_l
nodes:
- {id: 0, label: LOWBODY, length: 0.05795416233414529, volume: 0.13703981968444778,
  height: 0.611111111111111}
- {id: 1, label: ARM_C, length: 0.3209361634448584, volume: 0.1902329075882795, height: 0.7834967320261438}
- {id: 2, label: LEG_B, length: 0.22554773758523672, volume: 0.20856498873027796,
  height: 0.26422764227642276}
- {id: 3, label: LOWBODY, length: 0.05012530116065377, volume: 0.02734785875281743,
  height: 0.6708333333333335}
- {id: 4, label: BODY, length: 0.04385638940930935, volume: 0.07693463561232156, height: 0.7376543209876542}
- {id: 5, label: HEAD, length: 0.06526512117535742, volume: 0.12141247182569496, height: 0.9087301587301587}
- {id: 6, label: LEG_A, length: 0.236315124890439, volume: 0.2384673178061608, height: 0.25966183574879215}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 4]
- [1, 5]
- [2, 6]
- [3, 4]
- [4, 5]
