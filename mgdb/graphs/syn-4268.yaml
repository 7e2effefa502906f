id: syn-4268
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.17573368652692853, volume: 0.08693972179289026,
  height: 0.8192592592592591}
- {id: 1, label: BODY, length: 0.015519119800123781, volume: 0.014554353426069038,
  height: 0.8251851851851851}
- {id: 2, label: HEAD_UPARM, length: 0.07546326228464788, volume: 0.12957238536836682,
  height: 0.92}
- {id: 3, label: LEG_B, length: 0.2318000897131701, volume: 0.15507470376094798, height: 0.222}
- {id: 4, label: BODY_LEGS, length: 0.14642489860163208, volume: 0.35213807315816587,
  height: 0.6403555555555557}
- {id: 5, label: LEG_A, length: 0.23284162123421395, volume: 0.16743946419371458,
  height: 0.223}
- {id: 6, label: ARM_A, length: 0.12221732183928374, volume: 0.09428129829984544,
  height: 0.7039153439153442}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
