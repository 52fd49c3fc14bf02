# Check-in da companhia aérea Voe Exemplo (dados fictícios). Formato: docs/dialogue-scripts.md.
service: Voe Exemplo — check-in
presenter: default
look: { logo: logos/aeroporto.png, primary: "#4B2A7B", accent: "#FFB000", background: "#ECE9F1" }
timeouts: { reprompt_s: 15, more_time_s: 40, reset_s: 70 }
data: data/aeroporto-demo.yaml
start: inicio

nodes:
  inicio:
    say: "{saudacao}! Boas-vindas ao check-in da Voe Exemplo. Eu sou a Ana. O que deseja fazer?"
    options:
      - { key: 1, label: "Fazer check-in", next: localizador }
      - { key: 2, label: "Regras de bagagem", next: bagagem_regras }
      - { key: 9, label: "Falar com um atendente", next: atendente }
    noinput: "Escolha uma opção na tela. Se preferir, toque em Falar com um atendente."
    fail: atendente

  mais:
    say: "Posso ajudar em mais alguma coisa?"
    options:
      - { key: 1, label: "Fazer check-in", next: localizador }
      - { key: 2, label: "Regras de bagagem", next: bagagem_regras }
      - { key: 9, label: "Falar com um atendente", next: atendente }
      - { key: 0, label: "Encerrar", next: despedida }
    fail: despedida

  localizador:
    ask: { slot: localizador, kind: code, length: 6, confirm: true }
    say: "Digite o código da reserva. Ele tem seis letras e números e está no seu e-mail."
    noinput: >-
      Estou aguardando o código da reserva. Ele está na confirmação da compra; se não o
      encontrar, um atendente pode ajudar.
    nomatch:
      - "O código tem seis letras e números, como XK7P2Q. Tente de novo."
      - "Não encontrei esse código. Confira e digite de novo."
    fail: atendente
    next: reserva

  reserva:
    say: "Vou localizar a reserva."
    call: { service: reserva, send: [localizador], receive: [voo, destino, horario, data_voo], idempotent: true }
    next: passageiros
    on: { nao_encontrada: reserva_nao_encontrada, check_in_feito: check_in_feito }

  reserva_nao_encontrada:
    say: "Não encontrei a reserva {localizador:digits}. Confira o código no seu e-mail."
    options:
      - { key: 1, label: "Digitar de novo", next: localizador }
      - { key: 9, label: "Falar com um atendente", next: atendente }

  check_in_feito:
    say: "O check-in da reserva {localizador:digits} já foi feito. O cartão de embarque está no aplicativo e no seu e-mail."
    next: mais

  passageiros:
    ask: { slot: passageiros, kind: digits, min: 1, max: 9 }
    say: "Quantos passageiros desta reserva vão fazer o check-in agora?"
    nomatch: "Digite um número de um a nove."
    next: voo

  voo:
    say: >-
      A reserva {localizador:digits} é do voo {voo}, para {destino}, com saída às
      {horario:time} do dia {data_voo:date}, para {passageiros:count passageiro/passageiros}.
    next: assentos

  assentos:
    say: "Vou ver os assentos livres."
    call: { service: assentos, send: [localizador], receive: [poltrona_janela, poltrona_corredor], idempotent: true }
    next: assento
    on: { lotado: assento_mantido }

  assento_mantido:
    say: "O voo está cheio; o seu assento fica como está."
    next: bagagem

  assento:
    say: "Há poltronas livres na janela e no corredor. Qual assento prefere?"
    options:
      - { key: 1, label: "Janela", next: assento_janela }
      - { key: 2, label: "Corredor", next: assento_corredor }
      - { key: 3, label: "Manter o assento", next: bagagem }
    noinput: "Escolha janela, corredor ou manter o assento."

  assento_janela:
    say: "Pronto. Reservei a poltrona {poltrona_janela}, na janela."
    next: bagagem

  assento_corredor:
    say: "Pronto. Reservei a poltrona {poltrona_corredor}, no corredor."
    next: bagagem

  bagagem:
    say: "Vai despachar bagagem?"
    options:
      - { key: 1, label: "Sim", next: bagagem_malas }
      - { key: 2, label: "Não", next: emissao }

  bagagem_malas:
    ask: { slot: malas, kind: digits, min: 1, max: 3 }
    say: "Quantas malas vai despachar? Cada passageiro pode despachar até três."
    nomatch: "Digite um número de um a três."
    next: bagagem_etiquetas

  bagagem_etiquetas:
    say: "Certo. As etiquetas das malas serão impressas agora. Cole uma em cada mala e leve as malas ao balcão de despacho."
    next: emissao

  emissao:
    say: "Check-in feito! Vou emitir o cartão de embarque."
    call: { service: emitir_cartao, send: [localizador, passageiros], receive: [embarque, portao] }
    next: impressao

  impressao:
    say: "O cartão de embarque está sendo impresso. Retire-o na abertura abaixo da tela."
    wait: { service: cartao_impresso, send: [localizador], timeout_s: 40 }
    next: cartao_embarque
    on: { sem_papel: impressora_sem_papel }

  impressora_sem_papel:
    say: >-
      A impressora está sem papel. O cartão de embarque foi enviado para o seu e-mail. O
      embarque começa às {embarque:time}, no portão {portao}.
    next: despedida

  cartao_embarque:
    say: "O embarque começa às {embarque:time}, no portão {portao}."
    next: despedida

  bagagem_regras:
    say: >-
      Cada passageiro pode despachar malas de até {peso_mala} quilos. A bagagem de mão pode
      ter até {peso_mao} quilos e deve caber no compartimento acima da poltrona.
    next: mais

  atendente:
    handoff: true
    say: "Vou chamar um atendente. Aguarde um momento, por favor."

  despedida:
    end: true
    say: "Boa viagem! Obrigada por voar com a Voe Exemplo."
