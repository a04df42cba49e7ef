"""Phrasings written for the mechanisms, in neither direction set (pinned to unidic-lite).

Each row is ``(text, expected)`` like :mod:`tests.nlu.cases`; only the keys given are checked.
They check that a mechanism works on words and forms its rows were not written for.
"""

from __future__ import annotations

E, F, A, U, R, C, Q, X, J, D = ("emotion", "feedback", "accept", "undo", "replay", "command", "unknown", "explain",
                               "adjust", "degree")

UNSEEN: list[tuple[str, dict[str, object]]] = [
    # --- a line in question form asks; it is a request only as 〜てくれる？/〜できる？/a potential verb ---
    ("寂しいの？", {"intent": X}),
    ("これで合ってる？", {"intent": Q, "reply": "chitchat"}),
    ("あなたは散歩が好き？", {"intent": Q, "reply": "chitchat", "choices": []}),
    ("今日の調子はどう？", {"intent": Q, "choices": []}),
    ("もう少しゆっくり歩いてもらえる？", {"intent": J}),
    ("ちょっと弱めにできる？", {"intent": E, "basic": None}),
    ("三つ前に戻れる？", {"intent": U, "undo_steps": 3}),
    ("歩き方以外も変えられる？", {"intent": X}),
    # --- quitting and help by lemma, with thanks or a request verb around them ---
    ("そろそろ終わりにします。お疲れさまでした", {"intent": C, "command": "quit"}),
    ("もう終了で", {"intent": C, "command": "quit"}),
    ("本日はここまで", {"intent": C, "command": "quit"}),
    ("操作の説明を見せて", {"intent": C, "command": "help"}),
    ("使い方を表示して", {"intent": C, "command": "help"}),
    # --- replay verbs ---
    ("もういっかい流してくれる？", {"intent": R}),
    ("巻き戻して", {"intent": R}),
    ("もう一度再生して", {"intent": R}),
    # --- 〜は抜きで / 〜は勘弁 negate like なしで; そんなに〜なくていい tones the feeling down ---
    ("怒りは抜きで", {"intent": E, "negated": True, "excluded": ["angry"]}),
    ("びくびくするのは勘弁してほしい", {"intent": E, "negated": True, "excluded": ["fear"]}),
    ("悲しみは抜きにして、嬉しそうに", {"intent": E, "basic": "joy", "excluded": ["sad"]}),
    ("そこまでビクビクしなくていいよ", {"intent": E, "basic": "fear", "negated": False}),
    ("あんまり怒らなくてもいい", {"intent": E, "basic": "angry", "negated": False}),
    ("怖がらなくていい", {"intent": E, "negated": True, "excluded": ["fear"]}),
    # --- a laugh alone is small talk; praise of the actor too ---
    ("wwwwww", {"intent": Q, "reply": "chitchat"}),
    ("笑笑", {"intent": Q, "reply": "chitchat"}),
    ("草", {"intent": Q, "reply": "chitchat"}),
    ("あはははは", {"intent": Q, "reply": "chitchat"}),
    ("うきうき笑", {"intent": E, "basic": "joy"}),
    ("へえ、さすがだね", {"intent": Q, "reply": "chitchat"}),
    ("ふふ、可愛らしい", {"intent": Q, "reply": "chitchat"}),
    ("あなたのこと好きだな", {"intent": Q, "reply": "chitchat", "choices": []}),
    # --- refine: a right-direction judgement + a go-on part; fine: "almost" with or without it ---
    ("悪くないね、もうちょっとだけ", {"intent": F, "feedback": "refine"}),
    ("合ってる合ってる、もう少し", {"intent": F, "feedback": "refine", "basic": None}),
    ("いい線きてる、あと少し", {"intent": F, "feedback": "refine"}),
    ("この路線でもうちょい", {"intent": F, "feedback": "refine"}),
    ("方向性はいい、あとは微調整で", {"intent": F, "feedback": "refine"}),
    ("いい線いってるね", {"intent": F, "feedback": "fine"}),
    ("あと一歩なんだよな", {"intent": F, "feedback": "fine"}),
    ("ほぼほぼ合ってる、あとちょっと", {"intent": F, "feedback": "fine"}),
    ("いいね、もっと怖がって", {"intent": E, "basic": "fear"}),
    ("ｲｲﾈ ﾓｳｽｺｼ", {"intent": F, "feedback": "refine"}),
    # --- a verb of reduction (抑える, 控える, 減らす, 弱める) on a gait phrase lowers it ---
    ("弾むのを控えめにして", {"intent": J, "adjust": {"vertical_bounce": -1.0}}),
    ("キョロキョロするのを抑えて", {"intent": J, "adjust": {"glance": -1.0}}),
    ("腕振るの減らして", {"intent": J}),
    ("腕の振りを強めて", {"intent": J, "adjust": {"arm_swing": 1.0}}),
    # --- posture idioms asked together describe the body (adjust); one alone stays a feeling ---
    ("胸を張って、顎を上げて", {"intent": J}),
    ("背中を丸めて、肩をすくめて", {"intent": J, "adjust": {"trunk_lean": 1.0, "shoulder_raise": 1.0}}),
    ("胸を張って", {"intent": J, "basic": "joy"}),  # a posture on the walk shown; joy when none is
    ("背中を丸めて、とぼとぼ", {"intent": E, "basic": "sad"}),
    # --- feedback by meaning: the direction itself wrong, a thing apart, not even grazing, slightly off ---
    ("そもそも方向が違う", {"intent": F, "feedback": "coarse"}),
    ("根本からズレてる", {"intent": F, "feedback": "coarse"}),
    ("イメージとかけ離れてる", {"intent": F, "feedback": "coarse"}),
    ("まるで別人みたい", {"intent": F, "feedback": "coarse"}),
    ("かすってもいない", {"intent": F, "feedback": "coarse"}),
    ("ちょっとズレてるかな", {"intent": F, "feedback": "medium"}),
    ("ちげえよ", {"intent": F, "feedback": "medium"}),
    # --- the auxiliary ちゃう (〜てしまう) is not Kansai ちゃう (違う) ---
    ("悲しくなっちゃう感じで", {"intent": E, "basic": "sad"}),
    ("怒っちゃった感じ", {"intent": E, "basic": "angry"}),
    ("そんなんちゃうで", {"intent": F}),
    # --- accept: nothing to complain about; full marks; a bare score closing the line ---
    ("申し分ないです", {"intent": A}),
    ("言うことなし！", {"intent": A}),
    ("これで決定、5で", {"intent": A, "score": 5}),
    ("いいね、満点", {"intent": A, "score": 5}),
    ("二つ前", {"intent": U, "undo_steps": 2}),
    # --- another action stays out of scope whatever its degree; a request to explain a word ---
    ("ちょっとだけ歌ってみて", {"intent": Q, "reply": "scope"}),
    ("もっと踊るように歩いて", {"intent": E, "basic": "joy"}),
    ("『しょんぼり』について説明してください", {"intent": X}),
    ("「哀愁」とは何か教えていただけますか", {"intent": X}),
    # --- degree: トーンダウン / トーンアップ ---
    ("トーンダウンで", {"intent": E, "basic": None}),
    # --- a situation reads its outcome: the hope in a noun's description does not decide ---
    ("待ちに待った旅行が台無しになった日", {"intent": E, "basic": "sad"}),
    ("楽しみにしていた花火大会が延期になった夜", {"intent": E, "basic": "sad"}),
    ("怖い先輩に褒められた帰り", {"intent": E, "basic": "joy"}),
    ("楽しみにしてた試合に勝った帰り", {"intent": E, "basic": "joy"}),
    ("久しぶりに恋人に会いに行く朝", {"intent": E, "basic": "joy"}),
    # --- 〜はもういい / 〜はもう結構: enough of it (a negation), not praise ---
    ("しょんぼりするのはもういい", {"intent": E, "negated": True, "excluded": ["sad"]}),
    ("イライラはもう結構", {"intent": E, "negated": True, "excluded": ["angry"]}),
    ("もういい", {"intent": A}),
    # --- an explicit accept decides over a judgement (この感じ); a go-on verb still refines ---
    ("この雰囲気好き、決定で", {"intent": A}),
    ("いいね、その調子で仕上げて", {"intent": F, "feedback": "refine"}),
    ("OK、あとは細かいとこ詰めよう", {"intent": F, "feedback": "refine"}),
    # --- a question that requests no action is small talk ---
    ("散歩とかするの？", {"intent": Q, "reply": "chitchat"}),
    # --- a simile is a manner, not a request for another action ---
    ("踊るみたいに軽やかに", {"intent": E, "basic": "joy"}),
    ("踊ってください", {"intent": Q, "reply": "scope"}),
    # --- mixing words make every feeling named count; a hope that のに turns does not decide ---
    ("怒りと悲しみが入り混じった感じで", {"intent": Q, "choices": ["sad", "angry"]}),
    ("期待と不安が半分半分", {"intent": Q, "choices": ["joy", "fear"]}),
    ("わくわくしてたのに中止になった帰り", {"intent": E, "basic": "sad"}),
    # --- typed as it sounds: そお, びみょー, んー ---
    ("うれしそおな感じ", {"intent": E, "basic": "joy"}),
    ("んー、びみょーかな", {"intent": F, "feedback": "medium"}),
    # --- an assertion put as a question (〜じゃない？) is no negation and no question ---
    ("悪くないんじゃない？", {"intent": A}),
    ("いいじゃん？", {"intent": A}),
    ("寂しそうなんじゃない？", {"intent": X}),
    # --- feedback by meaning: not clicking, something missing, feeling off ---
    ("ピンと来ない", {"intent": F, "feedback": "medium"}),
    ("ちょっと違和感", {"intent": F, "feedback": "medium"}),
    ("うーん、物足りない", {"intent": F, "feedback": "fine"}),
    # --- small talk about the person's own state ---
    ("ちょっと休憩しよう", {"intent": Q, "reply": "chitchat"}),
    ("お腹減ったなあ", {"intent": Q, "reply": "chitchat"}),
]
