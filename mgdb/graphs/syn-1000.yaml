id: syn-1000
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17693289747577298, volume: 0.09750746006670176,
  height: 0.8751007252215954}
- {id: 1, label: LEG_B, length: 0.22282687095536347, volume: 0.24258381604353166,
  height: 0.2567004169148302}
- {id: 2, label: BODY, length: 0.06147416509570597, volume: 0.03343865192206424, height: 0.7710371819960861}
- {id: 3, label: LOWBODY, length: 0.06214781888919638, volume: 0.16894856942250305,
  height: 0.6584474885844751}
- {id: 4, label: HEAD, length: 0.08298544926512888, volume: 0.12962962962962962, height: 0.895738203957382}
- {id: 5, label: LEG_A, length: 0.21995258909223675, volume: 0.23152536422678602,
  height: 0.2567004169148302}
- {id: 6, label: ARM_A, length: 0.17368020922659552, volume: 0.09636650868878356,
  height: 0.8755036261079775}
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
