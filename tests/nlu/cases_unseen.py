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
    # === issue 15, generalisation round: lines of our own for each mechanism (in no direction set) ===
    # --- negation scope: 〜はいらない (UniDic reads はいら as 入る), 〜はもういい (いい read as 言う),
    #     〜そうじゃなくていい negates (そう is no extent word), そんなに/あんまり〜ないで tones down ---
    ("イライラはいらないよ", {"intent": E, "negated": True, "excluded": ["angry"]}),
    ("悲しそうじゃなくていいよ", {"intent": E, "negated": True, "excluded": ["sad"]}),
    ("怯えるのはもういい、明るくして", {"intent": E, "basic": "joy", "excluded": ["fear"]}),
    ("あんまりしょげないで", {"intent": E, "basic": "sad", "negated": False}),
    ("そこまでイライラしないで", {"intent": E, "basic": "angry", "intensity": 0.7}),
    ("部屋にはいらない", {"intent": Q}),
    # --- posture phrases (a noun or verb the gait table reads whole) adjust the walk shown;
    #     mimetic adverbs and feeling idioms stay feelings ---
    ("うつむいて歩いて", {"intent": J, "adjust": {"head_pitch": 1.0}, "basic": "sad"}),
    ("顎を引いて胸を張って", {"intent": J, "adjust": {"head_pitch": 1.0, "trunk_lean": -1.0}}),
    ("嬉しそうに背中を丸めて", {"intent": E, "basic": "joy", "adjust": {"trunk_lean": 1.0}}),
    ("猫背で", {"intent": J, "adjust": {"trunk_lean": 1.0}}),
    ("のろのろ", {"intent": E, "basic": "sad"}),
    ("肩を落として", {"intent": E, "basic": "sad"}),
    # --- degree paraphrases: steps, shares, もう一声 alone, acting verbs ---
    ("ボリュームを一段落として", {"intent": E, "basic": None, "intensity": 0.7}),
    ("テンションを二段階上げて", {"intent": E, "basic": None, "intensity": 1.3}),
    ("二割増しで", {"intent": E, "basic": None, "intensity": 1.3}),
    ("一割減で", {"intent": E, "basic": None, "intensity": 0.75}),
    ("全力でやって", {"intent": E, "basic": None, "intensity": 1.5}),
    ("軽めにやって", {"intent": E, "basic": None, "intensity": 0.7}),
    ("もう一声！", {"intent": E, "basic": None, "intensity": 1.25}),
    ("悪くない、もう一声", {"intent": F, "feedback": "refine"}),
    ("一段落したら", {"intent": Q}),
    # --- undo to an earlier walk judged better; the first walk by other words; 前より… is no undo ---
    ("前の前がよかった", {"intent": U, "undo_steps": 2}),
    ("三個前のほうがマシだった", {"intent": U, "undo_steps": 3}),
    ("振り出しに戻して", {"intent": U, "undo_steps": "first"}),
    ("さっきより近い", {"intent": Q}),
    # --- questions about the shell never act ---
    ("絵文字って通じるの？", {"intent": X}),
    ("関西弁でもわかる？", {"intent": X}),
    ("どこまで戻せる？", {"intent": X}),
    ("どんな単語なら使える？", {"intent": X}),
    ("三つ前に戻せる？", {"intent": U, "undo_steps": 3}),
    # --- keigo leave-taking, hedged accepts with a score, a verdict made stronger or weaker ---
    ("今日はこれで失礼します", {"intent": C, "command": "quit"}),
    ("まあこれでいいか、3点", {"intent": A, "score": 3}),
    ("まぁ一応これで。4点", {"intent": A, "score": 4}),
    ("だいぶ違う", {"intent": F, "feedback": "coarse"}),
    ("ちがうちがう、もっと怒って", {"intent": F, "feedback": "coarse", "basic": "angry"}),
    ("ちょっと違うってわけでもない", {"intent": F, "feedback": "fine"}),
    ("全然違うとまでは言わない", {"intent": F, "feedback": "medium"}),
    # --- out of scope: the object of a request that is not the walk; other actions ---
    ("照明を暗くして", {"intent": Q, "reply": "scope", "choices": []}),
    ("側転しながら歩いて", {"intent": Q, "reply": "scope", "choices": []}),
    ("プリンを妹に食べられた", {"intent": E, "basic": "angry"}),
    # --- situations against a feeling named: both, asked; the opposite of joy or sadness ---
    ("嬉しいけど試験に落ちた", {"intent": Q, "choices": ["joy", "sad"]}),
    ("合格したけど寂しい", {"intent": Q, "choices": ["joy", "sad"]}),
    ("悲しいのとは正反対で", {"intent": E, "basic": "joy", "excluded": ["sad"]}),
    ("怒ってるのとは逆で", {"intent": E, "negated": True, "excluded": ["angry"]}),
    ("へえ、すごいね", {"intent": Q, "reply": "chitchat"}),
    ("すごく", {"intent": E, "basic": None, "intensity": 1.4}),
    # --- typing slips: a long いい, swapped keys, a reduplication one kana off ---
    ("これでいいいね", {"intent": A}),
    ("ゆっくいr", {"intent": J, "adjust": {"speed": -1.0}}),
    ("かなしいs", {"intent": E, "basic": "sad"}),
    ("おどおおど", {"intent": E, "basic": "fear", "match": "typo"}),
    ("アンコール！", {"intent": R}),
    ("もう一回拝見できますでしょうか", {"intent": R}),
    ("前に戻すことってできる？", {"intent": X}),
    # --- そろそろ is slow only with a walk; alone it is a time word, never asked about ---
    ("そろそろ歩いてみて", {"intent": J, "adjust": {"speed": -1.0}}),
    ("そろそろ", {"intent": Q, "reply": "prompt", "choices": []}),
    # --- round 4: a typo is read only in the pieces UniDic broke (ちょっと is no ぎょっと) ---
    ("ちょっと速めに歩いて", {"intent": J, "adjust": {"speed": 0.6}}),
    ("ちょっとだけ控えめで", {"intent": E, "basic": None, "match": None}),
    # --- an ML-Ask set phrase never keys its bound noun alone (頭にくる is not 頭) ---
    ("頭を使って", {"intent": Q, "basic": None}),
    ("頭から見せて", {"intent": R}),
    # --- a verdict beside a gait change: adjust, with the verdict's level ---
    ("惜しい、歩幅をもう少し狭く", {"intent": J, "feedback": "fine", "adjust": {"walk_ratio": -0.7}}),
    ("全然ちがう、もっと背中を丸めて", {"intent": J, "feedback": "coarse", "adjust": {"trunk_lean": 1.3}}),
    ("ちょっとずれてる、腕はあまり振らないで", {"intent": J, "feedback": "medium"}),
    # --- a score on a named scale, stars, a score word ---
    ("十点満点で八点、これで", {"intent": A, "score": 4}),
    ("3段階で2かな、決定", {"intent": A, "score": 3}),
    ("★★★☆☆で決まり", {"intent": A, "score": 3}),
    ("満足度は5です", {"intent": A, "score": 5}),
    # --- replay nouns and 頭から ---
    ("リプレイして", {"intent": R}),
    ("見逃した。アンコール頼む", {"intent": R}),
    # --- an approximate OK is almost there (fine), not an accept ---
    ("八割がた正解", {"intent": F, "feedback": "fine"}),
    ("大方イメージ通り", {"intent": F, "feedback": "fine"}),
    # --- a degree then でいい is how much is wanted ---
    ("ちょっぴりでいいよ", {"intent": E, "basic": None, "intensity": 0.6}),
    ("少し程度でいいかな", {"intent": E, "basic": None, "intensity": 0.7}),
    ("ちょっとくらいでいい", {"intent": E, "basic": None, "intensity": 0.7}),
    # --- a negated direction is the opposite degree ---
    ("派手にしなくていいよ", {"intent": E, "basic": None, "intensity": 0.65}),
    ("抑えなくていい", {"intent": E, "basic": None, "intensity": 1.3}),
    ("強めにしないで", {"intent": E, "basic": None, "intensity": 0.65}),
    # --- verbs of taking out and 〜のは嫌 negate the feeling before them ---
    ("イライラした感じは取り除いて", {"intent": E, "negated": True, "excluded": ["angry"]}),
    ("しょんぼりしてるのは嫌", {"intent": E, "negated": True, "excluded": ["sad"]}),
    ("びくびくした部分は省いて", {"intent": E, "negated": True, "excluded": ["fear"]}),
    # --- a word of two feelings negated rules out both ---
    ("膝が笑うのはなしで", {"intent": E, "negated": True, "excluded": ["sad", "fear"]}),
    ("泣き笑いはいらない", {"intent": E, "negated": True, "excluded": ["joy", "sad"]}),
    # --- idioms and words with their dictionary sources ---
    ("へそを曲げたみたいに", {"intent": E, "basic": "angry"}),
    ("気を揉んでる感じ", {"intent": E, "basic": "fear"}),
    ("センチメンタルな感じで", {"intent": E, "basic": "sad"}),
    # --- double negation past ば and 言い切る ---
    ("楽しくないと言えば嘘になる", {"intent": E, "basic": "joy", "intensity": 0.85}),
    ("寂しくないとは言い切れない", {"intent": E, "basic": "sad", "intensity": 0.85}),
    # --- put off (後回し, 二の次) and put forward (前面, メイン) ---
    ("喜びは後回しで、悲しみをメインに", {"intent": E, "basic": "sad", "excluded": ["joy"]}),
    ("怒りは二の次にして、怖さを中心に", {"intent": E, "basic": "fear", "excluded": ["angry"]}),
    # --- right direction + not enough is refine ---
    ("方向は合ってる、でも物足りない", {"intent": F, "feedback": "refine"}),
    ("狙いはいい、まだ甘い", {"intent": F, "feedback": "refine"}),
    # --- まだ + a weak/strong predicate asks the opposite ---
    ("まだ悲しさが弱い", {"intent": E, "basic": "sad", "intensity": 1.3}),
    ("まだ怒りが強い", {"intent": E, "basic": "angry", "intensity": 0.65}),
    # --- a go-on phrase with a direction: refine by that much (round 6b; was a bare degree) ---
    ("この調子でもっと派手に", {"intent": "feedback", "feedback": "refine", "basic": None, "intensity": 1.455}),
    ("その感じでちょっと控えめに", {"intent": "feedback", "feedback": "refine", "basic": None, "intensity": 0.82}),
    # --- objects, props and companions are out of scope ---
    ("靴を白にして", {"intent": Q, "reply": "scope", "choices": []}),
    ("画面をもっと明るくして", {"intent": Q, "reply": "scope", "choices": []}),
    ("猫を抱っこして歩いて", {"intent": Q, "reply": "scope", "choices": []}),
    # --- clipped ぜんぜ; 180度 ---
    ("ぜんぜだめ", {"intent": F, "feedback": "coarse"}),
    ("180度ずれてる", {"intent": F, "feedback": "coarse"}),
    # --- a katakana loanword is never shredded into fillers ---
    ("マシマシで", {"intent": E, "basic": None, "intensity": 1.5}),
    ("ニアピンって感じ", {"intent": F, "feedback": "fine"}),
    # --- a share of the feeling ---
    ("6割くらいの感じで", {"intent": E, "basic": None, "intensity": 0.6}),
    ("150%で", {"intent": E, "basic": None, "intensity": 1.5}),
    ("テンション半分で", {"intent": E, "basic": None, "intensity": 0.6}),
    # --- a drawn-out final particle; ピンとこない ---
    ("ちょっと違うかなぁ", {"intent": F, "feedback": "medium"}),
    ("惜しいなぁ", {"intent": F, "feedback": "fine"}),
    ("なんかピンとこない", {"intent": F, "feedback": "medium"}),
    ("グッとこないんだよね", {"intent": F, "feedback": "medium"}),
    # --- gait parts and postures ---
    ("手振りを小さく", {"intent": J, "adjust": {"arm_swing": -1.0}}),
    ("目線を地面に落として", {"intent": J, "adjust": {"head_pitch": 1.0}}),
    ("しゃきっと歩いて", {"intent": J, "adjust": {"trunk_lean": -1.0}}),
    ("腰を丸めて歩いて", {"intent": J, "adjust": {"trunk_lean": 1.0}}),
    # --- undo to a walk the feeling describes ---
    ("さっきのしょんぼりしたやつに戻して", {"intent": U}),
    ("最初の怒ってたのに戻せる？", {"intent": U, "undo_steps": "first"}),
    # --- what is wanted (思ってたのは, 欲しいのは) wins over the walk described ---
    ("今のは嬉しそうだけど、欲しいのは寂しい感じ", {"intent": E, "basic": "sad"}),
    ("イメージしてたのは怖がってる感じ", {"intent": E, "basic": "fear"}),
    # --- lines the lead noticed (not from any table) ---
    ("ぜんぜちがう", {"intent": F, "feedback": "coarse"}),
    ("帽子を青くして", {"intent": Q, "reply": "scope", "choices": []}),
    ("背筋を丸めて", {"intent": J, "adjust": {"trunk_lean": 1.0}}),
    ("ほんのりでいいよ", {"intent": E, "basic": None, "intensity": 0.6}),
    ("ドキドキはいらないかな", {"intent": E, "negated": True, "excluded": ["joy", "fear"]}),
    # --- dialect verbs UniDic shreds, rewritten before tokenizing (dialect.tsv text rows) ---
    ("腹かいた感じで", {"intent": E, "basic": "angry"}),
    ("ごしゃいだ顔で歩いて", {"intent": E, "basic": "angry"}),
    ("おそがい夜道みたいに", {"intent": E, "basic": "fear"}),
    ("はぶてたみたいに", {"intent": E, "basic": "angry"}),
    ("ちむどんどんで", {"intent": E, "basic": "joy"}),
    # --- a passive verb is never read by the active word's reading (怒られた is no 怒って) ---
    ("先生に怒られた", {"intent": E, "basic": "sad"}),
    ("母に怒られたあとで", {"intent": E, "basic": "sad"}),
    # --- a half-width katakana verb is re-read (a loanword with fillers is not) ---
    ("ｶﾅｼｶﾞｯﾃﾙ感じで", {"intent": E, "basic": "sad"}),
    # --- a step before テンション; 引き算/足し算; 全身で; a gait part with 半分 ---
    ("もう一段階トーン上げて", {"intent": E, "basic": None}),
    ("少し引き算して", {"intent": E, "basic": None}),
    ("歩くペースは半分くらいで", {"intent": J, "adjust": {"speed": -1.0}}),
    ("天井を見上げながら歩いて", {"intent": J, "adjust": {"head_pitch": -1.0}}),
    # --- a sigh is a filler; できる after a manner noun is a request ---
    ("はあ、眠い", {"intent": Q, "reply": "chitchat"}),
    ("悲しげな感じにできる？", {"intent": E, "basic": "sad"}),
    # --- a concession, then the change asked: adjust ---
    ("表情はこのままでいいけど、歩幅は狭く", {"intent": J, "feedback": "fine", "adjust": {"walk_ratio": -1.0}}),
    # --- では＋ない in its own clause negates the word before the comma; どちらかといえば prefers ---
    ("怒り、ではなくて、悲しさ", {"intent": E, "basic": "sad", "excluded": ["angry"]}),
    ("どっちかっていうと怖い感じ", {"intent": E, "basic": "fear"}),
    # --- unfairness decides a situation (angry) ---
    ("不公平な扱いを受けた帰り", {"intent": E, "basic": "angry"}),
    ("先輩に理不尽に叱られたあと", {"intent": E, "basic": "angry"}),
]
