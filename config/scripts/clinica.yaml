# Recepção da Clínica Exemplo (dados fictícios). Formato: docs/dialogue-scripts.md.
service: Clínica Exemplo
presenter: default
look: { logo: logos/clinica.png, primary: "#00606A", accent: "#FFD166", background: "#E6F0F0" }
voice: { rate: 0.95 }
timeouts: { reprompt_s: 15, more_time_s: 40, reset_s: 70 }
data: data/clinica-demo.yaml
start: inicio

nodes:
  inicio:
    say: "{saudacao}! Aqui é a Clínica Exemplo. Eu sou a Ana. O que deseja fazer?"
    options:
      - { key: 1, label: "Marcar consulta", next: especialidade }
      - { key: 2, label: "Confirmar consulta", next: cpf_confirmar }
      - { key: 3, label: "Cancelar consulta", next: cpf_cancelar }
      - { key: 4, label: "Preparo para exames", next: exames }
      - { key: 9, label: "Falar com a recepção", next: recepcao }
    noinput: "Escolha uma opção na tela. Se preferir, toque em Falar com a recepção."
    fail: recepcao

  mais:
    say: "Posso ajudar em mais alguma coisa?"
    options:
      - { key: 1, label: "Marcar consulta", next: especialidade }
      - { key: 2, label: "Confirmar consulta", next: cpf_confirmar }
      - { key: 3, label: "Cancelar consulta", next: cpf_cancelar }
      - { key: 4, label: "Preparo para exames", next: exames }
      - { key: 9, label: "Falar com a recepção", next: recepcao }
      - { key: 0, label: "Encerrar", next: despedida }
    fail: despedida

  especialidade:
    say: "Com qual especialidade deseja marcar a consulta?"
    options:
      - { key: 1, label: "Clínica geral", next: dia, set: { especialidade: "clínica geral" } }
      - { key: 2, label: "Cardiologia", next: dia, set: { especialidade: "cardiologia" } }
      - { key: 3, label: "Dermatologia", next: dia, set: { especialidade: "dermatologia" } }
      - { key: 4, label: "Pediatria", next: dia, set: { especialidade: "pediatria" } }
    noinput: "Escolha a especialidade na tela."

  dia:
    ask: { slot: dia, kind: day }
    say: "Para que dia deste mês deseja a consulta? Digite o dia, de um a trinta e um."
    nomatch:
      - "Digite só o número do dia, por exemplo, 15."
      - "O dia vai de um a trinta e um. Se precisar, a recepção pode ajudar."
    fail: recepcao
    next: horarios_livres

  horarios_livres:
    say: "Vou ver a agenda de {especialidade} no {dia:date}."
    call: { service: horarios, send: [especialidade, dia], idempotent: true }
    next: marcar_cpf
    on: { sem_horarios: sem_horarios }

  sem_horarios:
    say: "Não há horários livres de {especialidade} no {dia:date}."
    options:
      - { key: 1, label: "Escolher outro dia", next: dia }
      - { key: 9, label: "Falar com a recepção", next: recepcao }

  # the CPF before the time: a time taken meanwhile is chosen again without typing it twice
  marcar_cpf:
    ask: { slot: cpf, kind: cpf, secret: true }
    say: "Há horários livres. Para marcar, digite o CPF do paciente, só os números."
    noinput: "Estou aguardando o CPF."
    nomatch:
      - "Esse CPF não é válido. Confira os números e digite de novo."
      - "O CPF tem onze dígitos. Se precisar, a recepção pode ajudar."
    fail: recepcao
    next: horario

  horario:
    say: "Temos estes horários livres. Qual prefere?"
    options:
      - { key: 1, label: "8h30", next: marcar, set: { horario: "08:30" } }
      - { key: 2, label: "10h", next: marcar, set: { horario: "10:00" } }
      - { key: 3, label: "14h", next: marcar, set: { horario: "14:00" } }
      - { key: 4, label: "16h30", next: marcar, set: { horario: "16:30" } }
      - { key: 9, label: "Falar com a recepção", next: recepcao }

  marcar:
    say: "Vou marcar a consulta."
    call: { service: marcar, send: [especialidade, dia, horario, cpf], receive: [protocolo] }
    next: marcado
    on: { horario_ocupado: horario_ocupado }

  horario_ocupado:
    say: "Esse horário acabou de ser ocupado. Escolha outro, por favor."
    taken: [horario]
    next: horario

  marcado:
    say: >-
      Consulta de {especialidade} marcada para o {dia:date}, às {horario:time}, protocolo
      {protocolo:digits}. Repito o protocolo: {protocolo:digits}. Chegue quinze minutos antes,
      com um documento com foto.
    next: mais

  cpf_confirmar:
    ask: { slot: cpf, kind: cpf, secret: true }
    say: "Para encontrar a sua consulta, digite o CPF do paciente."
    nomatch:
      - "Esse CPF não é válido. Confira os números e digite de novo."
      - "O CPF tem onze dígitos. Se precisar, a recepção pode ajudar."
    fail: recepcao
    next: consulta_confirmar

  consulta_confirmar:
    say: "Vou procurar a sua consulta."
    call: { service: consulta, send: [cpf], receive: [consulta_especialidade, consulta_data, consulta_hora, consulta_medica], idempotent: true }
    next: confirmar
    on: { nao_encontrada: consulta_nao_encontrada }

  consulta_nao_encontrada:
    say: "Não encontrei consulta marcada para o CPF {cpf}."
    options:
      - { key: 1, label: "Marcar consulta", next: especialidade }
      - { key: 9, label: "Falar com a recepção", next: recepcao }
      - { key: 0, label: "Voltar ao início", next: mais }

  confirmar:
    say: >-
      Encontrei uma consulta de {consulta_especialidade} em {consulta_data:date}, às
      {consulta_hora:time}, com a doutora {consulta_medica}. O que deseja fazer?
    options:
      - { key: 1, label: "Confirmar presença", next: confirmado }
      - { key: 2, label: "Cancelar a consulta", next: desmarcar }
      - { key: 9, label: "Falar com a recepção", next: recepcao }

  confirmado:
    say: "Presença confirmada. Até lá!"
    next: mais

  cpf_cancelar:
    ask: { slot: cpf, kind: cpf, secret: true }
    say: "Para cancelar, digite o CPF do paciente."
    nomatch:
      - "Esse CPF não é válido. Confira os números e digite de novo."
      - "O CPF tem onze dígitos. Se precisar, a recepção pode ajudar."
    fail: recepcao
    next: consulta_cancelar

  consulta_cancelar:
    say: "Vou procurar a sua consulta."
    call: { service: consulta, send: [cpf], receive: [consulta_especialidade, consulta_data, consulta_hora, consulta_medica], idempotent: true }
    next: cancelar
    on: { nao_encontrada: consulta_nao_encontrada }

  cancelar:
    say: "Deseja mesmo cancelar a consulta de {consulta_especialidade} em {consulta_data:date}?"
    options:
      - { key: 1, label: "Sim, cancelar", next: desmarcar }
      - { key: 2, label: "Não", next: mais }

  desmarcar:
    say: "Vou cancelar a consulta."
    call: { service: cancelar, send: [cpf, consulta_data, consulta_hora] }
    next: cancelado

  cancelado:
    say: "Consulta cancelada. Quando quiser, pode marcar outra por aqui mesmo."
    next: mais

  exames:
    say: "Para qual exame deseja as orientações de preparo?"
    options:
      - { key: 1, label: "Exame de sangue", next: exame_sangue }
      - { key: 2, label: "Ultrassom do abdome", next: exame_ultrassom }
      - { key: 3, label: "Teste ergométrico", next: exame_ergometrico }

  exame_sangue:
    say: "Para o exame de sangue, fique em jejum de oito horas. Pode beber água normalmente."
    next: mais

  exame_ultrassom:
    say: >-
      Para o ultrassom do abdome, fique em jejum de seis horas e beba quatro copos de água uma
      hora antes, sem urinar até o exame.
    next: mais

  exame_ergometrico:
    say: >-
      Para o teste ergométrico, venha com roupa leve e tênis, e faça uma refeição leve duas
      horas antes.
    next: mais

  recepcao:
    handoff: true
    say: "Vou chamar alguém da recepção. Aguarde um momento, por favor."

  despedida:
    end: true
    say: "Obrigada pela visita. A Clínica Exemplo deseja saúde para você!"
