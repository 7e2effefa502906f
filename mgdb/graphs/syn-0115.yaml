id: syn-0115
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16691873112229463, volume: 0.10549381749882611,
  height: 0.8390410958904111}
- {id: 1, label: LEG_B, length: 0.24292202247928488, volume: 0.24307403349506965,
  height: 0.40288022479803315}
- {id: 2, label: BODY, length: 0.08432938915281098, volume: 0.1984661136328064, height: 0.6789383561643836}
- {id: 3, label: HEAD, length: 0.07905176733345037, volume: 0.10909375489121928, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.2598593587898646, volume: 0.24056972922210046, height: 0.26891006551518754}
- {id: 5, label: ARM_A, length: 0.16691873112229466, volume: 0.10330255125997809,
  height: 0.8390410958904111}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
