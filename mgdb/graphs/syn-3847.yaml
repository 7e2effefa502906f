id: syn-3847
topology: ARM*2+BODY+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_A, length: 0.13030633687280957, volume: 0.07432522270974604,
  height: 0.6159420289855072}
- {id: 1, label: LEG_A, length: 0.25118679019480666, volume: 0.2312192527589416, height: 0.27209595959595956}
- {id: 2, label: BODY, length: 0.03353281980466779, volume: 0.06807605371626112, height: 0.6041666666666667}
- {id: 3, label: BODY_UPARM, length: 0.08404875973061246, volume: 0.160483978194389,
  height: 0.7294973544973544}
- {id: 4, label: LEG_B, length: 0.25503071751935696, volume: 0.22962372024996672,
  height: 0.2666666666666666}
- {id: 5, label: HEAD_UPARM, length: 0.08323587400060664, volume: 0.15157558835261264,
  height: 0.915954415954416}
- {id: 6, label: ARM_B, length: 0.16265870187713982, volume: 0.08469618401808268,
  height: 0.7394943019943021}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
