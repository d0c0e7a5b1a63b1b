# Coherent records: values that must tell one story are drawn together, as one record,
# never from separate pools (a mail's subject, body and attachment; a note's title and
# body; a file's name and content; a document and the folder it belongs in). The
# `combine` rules of tasks/coherence_lint.yaml keep templates from pairing the
# independent pools again.
pools:
  # A mail someone (one of `people`) sends: what it says, a fitting one-line reply, the
  # file it carries and the mail folder (mail's `mail_folders`) it would be filed under.
  mails:
    - {subject: Receipt for your deposit, body: Here is the receipt for the deposit you paid on Monday., reply: "Thanks, I have filed it.", attachment: deposit-receipt.pdf, folder: Receipts}
    - {subject: Taxi to the airport, body: I paid for the taxi to the airport and attached the receipt., reply: "Thanks, I will add it to my expense report.", attachment: taxi-receipt.pdf, folder: Receipts}
    - {subject: Conference travel plans, body: I booked our flights to the conference; we land on Tuesday at 6 PM., reply: "Sounds good, see you at the airport.", attachment: flight-itinerary.pdf, folder: Travel}
    - {subject: Boarding pass for Thursday, body: Your boarding pass for the Thursday flight is attached., reply: "Got it, thanks for checking me in.", attachment: boarding-pass.pdf, folder: Travel}
    - {subject: Photos from the trip, body: Here are the best photos from our weekend in the mountains., reply: "These are great, thank you for sharing!", attachment: trip-photos.zip, folder: Travel}
    - {subject: Draft of the proposal, body: The first draft of the proposal is ready and comments are welcome., reply: "Thank you, I will send my comments tomorrow.", attachment: proposal-draft.pdf, folder: Projects}
    - {subject: Updated project timeline, body: The launch moves to May 25 and the new timeline is attached., reply: "Thanks, I will update the plan.", attachment: project-timeline.pdf, folder: Projects}
    - {subject: Change of meeting room, body: Tomorrow's meeting moves to room 4B on the second floor., reply: "Thanks for the heads-up, see you there.", attachment: floor-plan.pdf, folder: Projects}
    - {subject: Grandma's birthday dinner, body: "Grandma's birthday dinner is on Sunday at 6; can you bring dessert?", reply: "Of course, I will bring a cake.", attachment: dinner-invitation.pdf, folder: Family}
    - {subject: Summer camp forms, body: The camp forms are due next Friday and I filled in the first page., reply: "Thanks, I will sign the rest tonight.", attachment: camp-forms.pdf, folder: Family}
    - {subject: Invoice 1042 overdue, body: Invoice 1042 is two weeks overdue; please let us know when it will be paid., reply: "Sorry for the delay, I will pay it today.", attachment: invoice-1042.pdf, folder: Clients}
    - {subject: Signed contract for review, body: Here is the signed contract; please countersign it and send it back., reply: "Thank you, I will sign it this afternoon.", attachment: signed-contract.pdf, folder: Clients}
    - {subject: Garden club newsletter, body: This month we plant tulips and hold the spring plant swap., reply: "Count me in for the plant swap.", attachment: garden-club-march.pdf, folder: Newsletters}
    - {subject: Neighborhood news for March, body: The street fair is on March 18 and volunteers are welcome., reply: "I can help at the street fair.", attachment: street-fair-flyer.pdf, folder: Newsletters}

  # A note: its title, its text, one more line that fits it, and the notes folder
  # (notes' `folder_names`) it belongs in. Bodies go into `matches` checkers: no regex
  # specials beyond '.' (no parentheses, +, ?, *, brackets).
  note_pages:
    - {title: Meeting Notes, body: We decided to move the launch to May., more: Send the summary to the team, folder: Work}
    - {title: Q3 Priorities, body: Hire two engineers and ship the mobile app., more: Review the budget in September, folder: Work}
    - {title: Weekly Goals, body: Finish the report and go running twice., more: Read one chapter every evening, folder: Personal}
    - {title: Reading List, body: "Piranesi, The Overstory and Educated.", more: Add Project Hail Mary, folder: Personal}
    - {title: Gift Ideas, body: A scarf for Mom and a puzzle for Sam., more: Order the gifts by Friday, folder: Personal}
    - {title: Recipes to Try, body: "Lentil soup, mushroom risotto and banana bread.", more: Buy saffron for the paella, folder: Recipes}
    - {title: Family Recipes, body: Grandma's apple pie uses six green apples., more: Ask Dad for the stew recipe, folder: Recipes}
    - {title: Packing List, body: "Passport, charger and sunglasses.", more: Pack the travel adapter, folder: Travel}
    - {title: Travel Plans, body: Fly to Lisbon on June 11 and stay four nights., more: Book a hotel near the river, folder: Travel}
    - {title: Trip Budget, body: "Flights 420, hotel 380, food about 200.", more: Set aside money for museum tickets, folder: Travel}
    - {title: Lecture Notes, body: Photosynthesis turns light into chemical energy., more: Review chapter 5 before the quiz, folder: School}
    - {title: Exam Schedule, body: Biology on Monday and history on Wednesday., more: Borrow the lab notes from Iris, folder: School}
    - {title: Project Ideas, body: A shared calendar for the whole team., more: Sketch a first prototype, folder: Projects}
    - {title: Launch Checklist, body: Test the sign-up form and update the press page., more: Send the release notes to support, folder: Projects}
    - {title: Morning Pages, body: Slept well and went for a long walk., more: Write down three good things, folder: Journal}
    - {title: Travel Journal, body: Day one in the old town and we loved it., more: Day two is a boat trip along the coast, folder: Journal}
    - {title: Grocery List, body: "Milk, eggs, bread and coffee beans.", more: Add olive oil and rice, folder: Home}
    - {title: Garden Plan, body: Plant tomatoes and basil along the south fence., more: Order mulch for the flower beds, folder: Home}
    - {title: Home Repairs, body: Fix the leaky faucet in the kitchen., more: Replace the hallway light bulb, folder: Home}

  # A plain-text file: its name, its one line of text, and a heading that fits it.
  text_docs:
    - {name: shopping-list.txt, heading: Shopping List, content: "Milk, eggs, bread and coffee beans."}
    - {name: quotes.txt, heading: Favorite Quotes, content: Simplicity is the ultimate sophistication.}
    - {name: recipe.txt, heading: Pancake Recipe, content: Mix two cups of flour with two eggs and a cup of milk.}
    - {name: meeting-notes.txt, heading: Meeting Notes, content: The launch moves to May and Priya owns the checklist.}
    - {name: reading-list.txt, heading: Reading List, content: "Piranesi, The Overstory and Educated."}
    - {name: packing-list.txt, heading: Packing List, content: "Passport, charger, sunglasses and a rain jacket."}
    - {name: agenda.txt, heading: Agenda, content: "Budget review at 10, then the hiring plan at 11."}
    - {name: ideas.txt, heading: Project Ideas, content: A shared calendar that suggests meeting times.}
    - {name: journal.txt, heading: Journal, content: Walked along the river and watched the sunset.}
    - {name: speech.txt, heading: Wedding Toast, content: Thank you all for coming to celebrate Sam and Rosa.}
    - {name: contacts.txt, heading: Contacts, content: "Plumber 555-0142, electrician 555-0177."}
    - {name: budget-notes.txt, heading: Budget Notes, content: "Rent 1200, groceries 400, savings 300 a month."}

  # A document and the Documents subfolder (`work_folders`) it belongs in.
  filed_documents:
    - {file: invoice-1042.pdf, folder: Invoices}
    - {file: invoice-1043.pdf, folder: Invoices}
    - {file: receipt-0931.pdf, folder: Receipts}
    - {file: hardware-store-receipt.pdf, folder: Receipts}
    - {file: tax-return-2025.pdf, folder: Taxes 2026}
    - {file: w2-2026.pdf, folder: Taxes 2026}
    - {file: apollo-requirements.pdf, folder: Project Apollo}
    - {file: client-brief-contoso.pdf, folder: Client Work}
    - {file: boarding-pass.pdf, folder: Travel}
    - {file: hotel-booking.pdf, folder: Travel}
    - {file: lasagna-recipe.pdf, folder: Recipes}
    - {file: lease.pdf, folder: Contracts}
    - {file: insurance-policy.pdf, folder: Contracts}
    - {file: bank-statement-march.pdf, folder: Budget}
    - {file: sales-report-q3.pdf, folder: Reports}
    - {file: course-syllabus.pdf, folder: School}

  # A short document to correct: a note title and a file name that fit it, its text
  # (`before`, the word `old` in it twice), the word that replaces `old` and the text
  # once every `old` is replaced (`after`; tests/test_coherence.py checks it is exactly
  # that). `new` may contain `old` (Sept -> September): checkers compare the whole text.
  revisions:
    - {title: Banner Vote, file: banner-vote.txt, old: colour, new: color, before: "Pick a colour for the club banner. The colour vote closes on Friday.", after: "Pick a color for the club banner. The color vote closes on Friday."}
    - {title: Team Standup, file: standup.txt, old: Monday, new: Tuesday, before: "The standup is on Monday at 9:30. Bring the sprint board on Monday.", after: "The standup is on Tuesday at 9:30. Bring the sprint board on Tuesday."}
    - {title: Budget Plan, file: budget-plan.txt, old: "2025", new: "2026", before: "The 2025 budget covers rent and travel. Review the 2025 numbers in March.", after: "The 2026 budget covers rent and travel. Review the 2026 numbers in March."}
    - {title: Logo Project, file: logo-project.txt, old: Acme, new: Contoso, before: "Acme wants the new logo by June. Send the Acme invoice when it is done.", after: "Contoso wants the new logo by June. Send the Contoso invoice when it is done."}
    - {title: Board Report, file: board-report.txt, old: draft, new: final, before: "Version: draft. Print the draft copy for the board meeting.", after: "Version: final. Print the final copy for the board meeting."}
    - {title: Party Plan, file: party-plan.txt, old: teh, new: the, before: "Buy teh balloons on Friday. Pick up teh cake at noon.", after: "Buy the balloons on Friday. Pick up the cake at noon."}
    - {title: School Calendar, file: school-calendar.txt, old: Sept, new: September, before: "Classes start on Sept 4. Parents' evening is on Sept 19.", after: "Classes start on September 4. Parents' evening is on September 19."}
    - {title: Road Trip, file: road-trip.txt, old: approx., new: approximately, before: "The drive takes approx. 3 hours. Fuel costs approx. 60 dollars.", after: "The drive takes approximately 3 hours. Fuel costs approximately 60 dollars."}
